#include "sim/cascade.h"

#include <algorithm>
#include <cmath>

namespace sdhcal::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Photon conversion length: 9/7 X0 (PDG RPP §34.4.5).
constexpr double kConversionLengthX0 = 9.0 / 7.0;

double SamplePt(double mean_pt, Rng& rng) { return rng.Gamma(2.0) * 0.5 * mean_pt; }

// Direction of a particle of momentum p with transverse momentum pt around u.
Vec3 EmissionDirection(const Vec3& u, double p, double pt, Rng& rng) {
  const double cos_theta =
      pt < p ? std::sqrt(std::max(0.0, 1.0 - (pt / p) * (pt / p))) : rng.Uniform(-1.0, 1.0);
  return Rotate(u, cos_theta, kTwoPi * rng.Uniform());
}

}  // namespace

Cascade::Cascade(const CascadeModel& model, const EmShowerConfig& em, const Material& material,
                 const Geometry& geometry)
    : model_(model),
      em_(em),
      material_(material),
      geometry_(geometry),
      pion_(material, kPionMass),
      proton_(material, kProtonMass),
      muon_(material, kMuonMass) {}

const RangeTable& Cascade::range_table(Species s) const {
  if (s == Species::kProton) return proton_;
  if (s == Species::kMuMinus || s == Species::kMuPlus) return muon_;
  return pion_;
}

bool Cascade::Inside(const Vec3& p) const {
  return p.z >= std::min(0.0, em_.z_front_cm) &&
         p.z <= (geometry_.n_layers - 1) * geometry_.layer_pitch_cm && p.x >= 0 &&
         p.x <= geometry_.WidthX() && p.y >= 0 && p.y <= geometry_.WidthY();
}

void Cascade::Run(Species primary, double kinetic_gev, const Vec3& pos, const Vec3& dir, Rng& rng,
                  std::vector<GapCrossing>* crossings, std::vector<SegmentDraft>* segments,
                  CascadeStats* stats) const {
  std::vector<Particle> stack;
  stack.reserve(256);
  stack.push_back({primary, kinetic_gev, pos, dir});
  int followed = 0;
  const Output out{crossings, segments, stats, &followed};
  Drain(&stack, /*primary_first=*/true, rng, out);
  stats->particles = followed;
}

void Cascade::Drain(std::vector<Particle>* stack, bool primary_first, Rng& rng,
                    const Output& out) const {
  bool is_primary = primary_first;
  while (!stack->empty() && *out.followed < model_.max_particles) {
    const Particle p = stack->back();
    stack->pop_back();
    ++*out.followed;
    const bool primary_here = is_primary;
    is_primary = false;
    switch (p.species) {
      case Species::kPiPlus:
      case Species::kPiMinus:
      case Species::kProton:
      case Species::kMuMinus:
      case Species::kMuPlus:
        FollowCharged(p, primary_here, rng, stack, out);
        break;
      case Species::kNeutron:
        FollowNeutron(p, rng, stack, out);
        break;
      case Species::kPhoton:
        FollowPhoton(p, rng, out);
        break;
      case Species::kElectron:
        FollowElectron(p, primary_here, rng, out);
        break;
      case Species::kPi0:
        DecayPi0(p, rng, stack);
        break;
    }
  }
}

void Cascade::FollowCharged(const Particle& p, bool primary_here, Rng& rng,
                            std::vector<Particle>* stack, const Output& out) const {
  const double pitch = geometry_.layer_pitch_cm;
  const double lambda_i = material_.lambda_i_cm;
  std::vector<GapCrossing>* crossings = out.crossings;
  std::vector<SegmentDraft>* segments = out.segments;
  CascadeStats* stats = out.stats;
  if (p.kinetic_gev < model_.charged_cut_gev) return;
  const bool muon = p.species == Species::kMuMinus || p.species == Species::kMuPlus;
  const RangeTable& table = range_table(p.species);
  TransportContext ctx;
  ctx.geometry = &geometry_;
  ctx.material = &material_;
  ctx.range = &table;
  ctx.z_front_cm = em_.z_front_cm;
  ctx.lambda_cm = muon ? 0.0
                       : lambda_i * (p.species == Species::kProton ? model_.nucleon_lambda_factor
                                                                   : model_.pion_lambda_factor);
  const int32_t seg = static_cast<int32_t>(segments->size());
  SegmentDraft draft;
  draft.pdg = Pdg(p.species);
  draft.energy_gev = p.kinetic_gev + table.mass();
  draft.start = p.pos;
  const size_t before = crossings->size();
  // The beam particle starts on gap 0 and crosses it.
  const int k0 = static_cast<int>(std::lround(p.pos.z / pitch));
  if (primary_here && std::fabs(p.pos.z - k0 * pitch) < 1e-9 && k0 >= 0 &&
      k0 < geometry_.n_layers) {
    crossings->push_back({seg, k0, static_cast<float>(p.pos.x), static_cast<float>(p.pos.y),
                          static_cast<float>(table.RelativeDedx(p.kinetic_gev) /
                                             std::max(std::fabs(p.dir.z), 0.2))});
    draft.first_layer = draft.last_layer = k0;
  }
  // Three channels share one exponential path: coherent elastic (σ_el − σ_qe), quasi-elastic
  // (σ_qe) and inelastic (σ_in, whose length is ctx.lambda_cm), the rates in units of σ_in.
  // The first two turn the particle, which goes on as the same segment.
  const double elastic =
      muon ? 0.0
           : (p.species == Species::kProton ? model_.nucleon_elastic_ratio
                                            : model_.pion_elastic_ratio);
  const double quasi = muon ? 0.0 : model_.quasi_elastic_probability;
  const double coherent = std::max(0.0, elastic - quasi);
  const double total = 1.0 + coherent + quasi;
  if (ctx.lambda_cm > 0) ctx.lambda_cm /= total;
  const double p_coh = coherent / total, p_turn = p_coh + quasi / total;
  Vec3 leg_pos = p.pos, leg_dir = p.dir;
  double leg_t = p.kinetic_gev;
  TransportResult r;
  for (int leg = 0; leg < 64; ++leg) {
    r = TransportCharged(ctx, leg_pos, leg_dir, leg_t, seg, rng, crossings);
    if (r.first_layer >= 0) {
      draft.first_layer =
          draft.first_layer < 0 ? r.first_layer : std::min(draft.first_layer, r.first_layer);
      draft.last_layer = std::max(draft.last_layer, r.last_layer);
    }
    // Without elastic channels no number is drawn: the events are those of the model before.
    if (r.fate != Fate::kInteracted || !(p_turn > 0)) break;
    const double u = rng.Uniform();
    if (u >= p_turn) break;  // inelastic
    leg_pos = r.end;
    leg_dir = r.dir;
    leg_t = r.kinetic_gev;
    if (u < p_coh) {
      const double pm = std::sqrt(leg_t * (leg_t + 2.0 * table.mass()));
      leg_dir = ElasticDirection(r.dir, pm, rng);
    } else if (!QuasiElastic(p.species, &leg_t, &leg_dir, leg_pos, rng, stack)) {
      continue;  // no transfer above the binding energy: nothing happens
    }
    r.fate = Fate::kEscaped;  // in case the guard ends the loop
  }
  draft.end = r.end;
  draft.crossings = static_cast<int>(crossings->size() - before);
  segments->push_back(draft);
  if (r.fate == Fate::kEscaped) stats->escaped_gev += r.kinetic_gev;
  if (r.fate == Fate::kInteracted) {
    if (primary_here) stats->first_interaction_z_cm = r.end.z;
    Interact(p.species, r.kinetic_gev, r.end, r.dir, rng, stack);
  }
}

void Cascade::FollowNeutron(const Particle& p, Rng& rng, std::vector<Particle>* stack,
                            const Output& out) const {
  const double steel_fraction = geometry_.absorber_cm / geometry_.layer_pitch_cm;
  const double lambda_i = material_.lambda_i_cm;
  std::vector<GapCrossing>* crossings = out.crossings;
  std::vector<SegmentDraft>* segments = out.segments;
  CascadeStats* stats = out.stats;
  if (p.kinetic_gev > model_.neutron_cascade_cut_gev) {
    const double d = rng.Exponential() * lambda_i * model_.nucleon_lambda_factor / steel_fraction;
    const Vec3 end = p.pos + p.dir * d;
    if (Inside(end)) {
      Interact(Species::kNeutron, p.kinetic_gev, end, p.dir, rng, stack);
    } else {
      stats->escaped_gev += p.kinetic_gev;
    }
  } else {
    SparseNeutronHits(p.pos, rng, crossings, segments);
  }
}

void Cascade::FollowPhoton(const Particle& p, Rng& rng, const Output& out) const {
  const double steel_fraction = geometry_.absorber_cm / geometry_.layer_pitch_cm;
  std::vector<GapCrossing>* crossings = out.crossings;
  std::vector<SegmentDraft>* segments = out.segments;
  CascadeStats* stats = out.stats;
  if (p.kinetic_gev < model_.photon_cut_gev) return;
  const double d = rng.Exponential() * kConversionLengthX0 * material_.x0_cm / steel_fraction;
  const Vec3 start = p.pos + p.dir * d;
  if (!Inside(start)) {
    stats->escaped_gev += p.kinetic_gev;
    return;
  }
  stats->em_energy_gev += p.kinetic_gev;
  const int32_t seg = static_cast<int32_t>(segments->size());
  const EmShowerSummary s = GenerateEmShower(em_, material_, geometry_, p.kinetic_gev, start, p.dir,
                                             seg, false, rng, crossings);
  SegmentDraft draft;
  draft.pdg = 22;
  draft.energy_gev = p.kinetic_gev;
  draft.start = start;
  draft.end = s.crossings > 0 ? s.end : start;
  draft.first_layer = s.first_layer;
  draft.last_layer = s.last_layer;
  draft.crossings = s.crossings;
  segments->push_back(draft);
  Photonuclear(p.kinetic_gev, start, p.dir, s, rng, out);
}

void Cascade::FollowElectron(const Particle& p, bool primary_here, Rng& rng,
                             const Output& out) const {
  std::vector<GapCrossing>* crossings = out.crossings;
  std::vector<SegmentDraft>* segments = out.segments;
  CascadeStats* stats = out.stats;
  const double energy = p.kinetic_gev + kElectronMass;
  stats->em_energy_gev += energy;
  const int32_t seg = static_cast<int32_t>(segments->size());
  const EmShowerSummary s = GenerateEmShower(em_, material_, geometry_, energy, p.pos, p.dir, seg,
                                             primary_here, rng, crossings);
  SegmentDraft draft;
  draft.pdg = 11;
  draft.energy_gev = energy;
  draft.start = p.pos;
  draft.end = s.crossings > 0 ? s.end : p.pos;
  draft.first_layer = s.first_layer;
  draft.last_layer = s.last_layer;
  draft.crossings = s.crossings;
  segments->push_back(draft);
  Photonuclear(energy, p.pos, p.dir, s, rng, out);
}

void Cascade::DecayPi0(const Particle& p, Rng& rng, std::vector<Particle>* stack) const {
  // Two-body decay, isotropic in the rest frame.
  const double e = p.kinetic_gev + kPi0Mass;
  const double beta = std::sqrt(std::max(0.0, 1.0 - (kPi0Mass / e) * (kPi0Mass / e)));
  const double c = rng.Uniform(-1.0, 1.0);
  const double phi = kTwoPi * rng.Uniform();
  for (int n = 0; n < 2; ++n) {
    const double cs = n == 0 ? c : -c;
    const double e_gamma = 0.5 * e * (1.0 + beta * cs);
    const double cos_lab = (cs + beta) / (1.0 + beta * cs);
    stack->push_back({Species::kPhoton, e_gamma, p.pos,
                      Rotate(p.dir, cos_lab, n == 0 ? phi : phi + 0.5 * kTwoPi)});
  }
}

void Cascade::SparseNeutronHits(const Vec3& pos, Rng& rng, std::vector<GapCrossing>* crossings,
                                std::vector<SegmentDraft>* segments) const {
  const int64_t n = rng.Poisson(model_.neutron_sparse_hits);
  const double pitch = geometry_.layer_pitch_cm;
  for (int64_t m = 0; m < n; ++m) {
    const Vec3 dir = Rotate(Vec3{0, 0, 1}, rng.Uniform(-1.0, 1.0), kTwoPi * rng.Uniform());
    const Vec3 q = pos + dir * (rng.Exponential() * model_.neutron_sparse_distance_cm);
    const int k = static_cast<int>(std::lround(q.z / pitch));
    if (k < 0 || k >= geometry_.n_layers || q.x < 0 || q.x >= geometry_.WidthX() || q.y < 0 ||
        q.y >= geometry_.WidthY()) {
      continue;
    }
    const int32_t seg = static_cast<int32_t>(segments->size());
    crossings->push_back({seg, k, static_cast<float>(q.x), static_cast<float>(q.y), 1.f});
    SegmentDraft draft;
    draft.pdg = 11;  // a Compton electron from a capture or de-excitation photon
    draft.energy_gev = 0.001;
    draft.start = draft.end = Vec3{q.x, q.y, k * pitch};
    draft.first_layer = draft.last_layer = k;
    draft.crossings = 1;
    segments->push_back(draft);
  }
}

void Cascade::Interact(Species projectile, double kinetic_gev, const Vec3& pos, const Vec3& dir,
                       Rng& rng, std::vector<Particle>* stack) const {
  const CascadeModel& m = model_;
  const double e = kinetic_gev;
  if (!(e > 0)) return;
  const double log_e = std::log1p(e);
  const bool below_threshold = e < m.meson_threshold_gev;
  // Nuclear break-up: knock-on nucleons at large angles, then evaporation neutrons.
  const double knockon_cap = below_threshold ? e : m.knockon_energy_fraction_max * e;
  double used = 0;
  const int64_t n_knockon = rng.Poisson(m.knockon_k0 + m.knockon_k1 * log_e);
  for (int64_t n = 0; n < n_knockon; ++n) {
    double t = rng.Exponential() * m.knockon_mean_gev;
    if (used + t + m.binding_energy_gev > knockon_cap) {
      t = knockon_cap - used - m.binding_energy_gev;  // the last nucleon takes what is left
      if (t <= 0) break;
    }
    used += t + m.binding_energy_gev;
    const Species s =
        rng.Uniform() < m.knockon_proton_fraction ? Species::kProton : Species::kNeutron;
    const double cos_theta = 2.0 * std::pow(rng.Uniform(), m.knockon_forward) - 1.0;
    stack->push_back({s, t, pos, Rotate(dir, cos_theta, kTwoPi * rng.Uniform())});
  }
  const int64_t n_evap = rng.Poisson(m.evaporation_e0 + m.evaporation_e1 * log_e);
  for (int64_t n = 0; n < n_evap; ++n) {
    const double t = rng.Gamma(2.0) * 0.5 * m.evaporation_mean_gev;
    if (used + t + m.binding_energy_gev > e) break;
    used += t + m.binding_energy_gev;
    stack->push_back({Species::kNeutron, t, pos, dir});  // direction irrelevant: sparse hits
  }
  const double e_mes = e - used;
  if (below_threshold || e_mes < m.meson_threshold_gev) return;  // the rest excites the nucleus

  // Leading particle.
  const double g1 = rng.Gamma(m.leading_alpha), g2 = rng.Gamma(m.leading_beta);
  const double t_lead = e_mes * g1 / (g1 + g2);
  Species lead = projectile;
  if (projectile == Species::kPiPlus || projectile == Species::kPiMinus) {
    if (rng.Uniform() < m.charge_exchange_probability) lead = Species::kPi0;
  } else if (projectile == Species::kPhoton) {
    // Vector-meson dominance: the photon interacts as a ρ0 (Bauer et al., Rev. Mod. Phys. 50
    // (1978) 261), whose inelastic interaction leads with a π+, π− or π0 alike (isospin).
    const double u = rng.Uniform();
    lead = u < 1.0 / 3.0 ? Species::kPi0 : (u < 2.0 / 3.0 ? Species::kPiPlus : Species::kPiMinus);
  } else if (rng.Uniform() < 0.3) {
    lead = projectile == Species::kProton ? Species::kNeutron : Species::kProton;
  }
  {
    const double mass = Mass(lead);
    const double p = std::sqrt(t_lead * (t_lead + 2.0 * mass));
    stack->push_back(
        {lead, t_lead, pos, EmissionDirection(dir, p, SamplePt(m.mean_pt_gev, rng), rng)});
  }
  // Produced mesons share the rest (total energies, flat on the simplex).
  const double e_rest = e_mes - t_lead;
  const double ln = std::log(e_mes);
  const double mean_n =
      std::max(0.0, m.multiplicity_a + m.multiplicity_b * ln + m.multiplicity_c * ln * ln);
  const int64_t n_mes = std::max<int64_t>(1, rng.Poisson(mean_n));
  double weights[256];
  const int count = static_cast<int>(std::min<int64_t>(n_mes, 256));
  double sum_w = 0;
  for (int n = 0; n < count; ++n) sum_w += (weights[n] = rng.Exponential());
  for (int n = 0; n < count; ++n) {
    const double u = rng.Uniform();
    const Species s =
        u < m.pi0_probability
            ? Species::kPi0
            : (u < 0.5 * (1.0 + m.pi0_probability) ? Species::kPiPlus : Species::kPiMinus);
    const double mass = Mass(s);
    const double en = e_rest * weights[n] / sum_w;
    if (en <= mass) continue;  // below the pion mass: absorbed (invisible)
    const double p = std::sqrt(en * en - mass * mass);
    stack->push_back(
        {s, en - mass, pos, EmissionDirection(dir, p, SamplePt(m.mean_pt_gev, rng), rng)});
  }
}

}  // namespace sdhcal::sim
