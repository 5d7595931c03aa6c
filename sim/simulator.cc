#include "sim/simulator.h"

#include <cmath>
#include <stdexcept>

#include "sim/cascade.h"
#include "sim/config_text.h"
#include "sim/digitizer.h"

namespace sdhcal {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

sim::Species ParseParticle(const std::string& name) {
  if (name == "pi-") return sim::Species::kPiMinus;
  if (name == "pi+") return sim::Species::kPiPlus;
  if (name == "e-") return sim::Species::kElectron;
  if (name == "mu-") return sim::Species::kMuMinus;
  if (name == "mu+") return sim::Species::kMuPlus;
  if (name == "proton") return sim::Species::kProton;
  throw std::invalid_argument("unknown particle '" + name +
                              "' (known: pi-, pi+, e-, mu-, mu+, proton)");
}

sim::Material MaterialFor(const Geometry& g) {
  sim::Material m;
  m.x0_cm = g.x0_cm;
  m.lambda_i_cm = g.lambda_i_cm;
  return m;
}

sim::CascadeModel ModelFor(const SimConfig& c) {
  sim::CascadeModel m = sim::ModelByName(c.model);
  if (!(c.multiplicity_scale > 0) || !(c.pt_scale > 0)) {
    throw std::invalid_argument("multiplicity and pt scales must be positive");
  }
  m.multiplicity_a *= c.multiplicity_scale;
  m.multiplicity_b *= c.multiplicity_scale;
  m.multiplicity_c *= c.multiplicity_scale;
  m.mean_pt_gev *= c.pt_scale;
  return m;
}

sim::DigitizerConfig DigitizerFor(const SimConfig& c) {
  sim::DigitizerConfig d;
  d.efficiency = c.efficiency;
  d.layer_efficiency = c.layer_efficiency;
  d.dead_asics = c.dead_asics;
  d.mip_multiplicity = c.mip_multiplicity;
  d.noise_hits_per_event = c.noise_hits_per_event;
  d.charge_mean_pc = c.charge_mean_pc;
  d.polya_shape = c.polya_shape;
  return d;
}

}  // namespace

SimScratch::SimScratch() : digitizer(std::make_unique<sim::DigitizerScratch>()) {}
SimScratch::~SimScratch() = default;

Simulator::Simulator(const SimConfig& config, const Geometry& geometry)
    : config_(config), geometry_(geometry) {
  const sim::Species s = ParseParticle(config.particle);
  primary_ = static_cast<int>(s);
  primary_mass_ = sim::Mass(s);
  if (!(config.energy_gev > primary_mass_) || !std::isfinite(config.energy_gev)) {
    throw std::invalid_argument("beam energy must exceed the particle mass");
  }
  if (!(config.beam_sigma_cm >= 0) || !std::isfinite(config.beam_theta_deg) ||
      !std::isfinite(config.beam_phi_deg) || !(std::fabs(config.beam_theta_deg) < 90.0)) {
    throw std::invalid_argument("beam sigma must be >= 0 and |theta| < 90 degrees");
  }
  if (!(config.em_track_length_scale > 0)) {
    throw std::invalid_argument("EM track-length scale must be positive");
  }
  if (config.front_absorber_layers < 0 || config.front_absorber_layers > 10) {
    throw std::invalid_argument("front absorber layers must be in 0 … 10");
  }
  sim::EmShowerConfig em;
  em.track_length_scale = config.em_track_length_scale;
  em.z_front_cm = -config.front_absorber_layers * geometry.layer_pitch_cm;
  cascade_ = std::make_unique<sim::Cascade>(ModelFor(config), em, MaterialFor(geometry), geometry);
  digitizer_ = std::make_unique<sim::Digitizer>(DigitizerFor(config), geometry);
}

Simulator::~Simulator() = default;

void Simulator::Generate(uint64_t event_number, SimEvent* out) const {
  thread_local SimScratch scratch;
  Generate(event_number, out, &scratch);
}

void Simulator::Generate(uint64_t event_number, SimEvent* out, SimScratch* scratch) const {
  Rng rng(config_.seed, event_number);
  const double bx = config_.beam_x_cm.value_or(0.5 * geometry_.WidthX());
  const double by = config_.beam_y_cm.value_or(0.5 * geometry_.WidthY());
  sim::Vec3 pos{bx + config_.beam_sigma_cm * rng.Normal(),
                by + config_.beam_sigma_cm * rng.Normal(),
                -config_.front_absorber_layers * geometry_.layer_pitch_cm};
  const double th = config_.beam_theta_deg * kDegree, ph = config_.beam_phi_deg * kDegree;
  const sim::Vec3 dir{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};

  auto& crossings = scratch->crossings;
  auto& drafts = scratch->drafts;
  crossings.clear();
  drafts.clear();
  sim::CascadeStats stats;
  cascade_->Run(static_cast<sim::Species>(primary_), config_.energy_gev - primary_mass_, pos,
                dir, rng, &crossings, &drafts, &stats);

  // Number the segments that crossed a gap 0 … n−1 in creation order.
  auto& renumber = scratch->renumber;
  renumber.assign(drafts.size(), -1);
  out->segments.clear();
  for (size_t d = 0; d < drafts.size(); ++d) {
    const sim::SegmentDraft& s = drafts[d];
    if (s.crossings <= 0) continue;
    renumber[d] = static_cast<int32_t>(out->segments.size());
    TruthSegment t;
    t.run = config_.run;
    t.event = event_number;
    t.segment = renumber[d];
    t.pdg = s.pdg;
    t.energy_gev = s.energy_gev;
    t.x0_cm = s.start.x;
    t.y0_cm = s.start.y;
    t.z0_cm = s.start.z;
    t.x1_cm = s.end.x;
    t.y1_cm = s.end.y;
    t.z1_cm = s.end.z;
    t.first_layer = s.first_layer;
    t.last_layer = s.last_layer;
    out->segments.push_back(t);
  }
  for (sim::GapCrossing& c : crossings) c.segment = renumber[c.segment];

  out->event.run = config_.run;
  out->event.event = event_number;
  digitizer_->Digitize(crossings, rng, scratch->digitizer.get(), &out->event.hits);
  out->em_energy_gev = stats.em_energy_gev;
  out->first_interaction_z_cm = stats.first_interaction_z_cm;
  out->beam_x_cm = pos.x;
  out->beam_y_cm = pos.y;
}

RunMetadata Simulator::Metadata() const {
  const SimConfig& c = config_;
  const Geometry& g = geometry_;
  RunMetadata m;
  m.Set("run", std::to_string(c.run));
  m.Set("particle", c.particle);
  m.Set("energy_gev", FormatDouble(c.energy_gev));
  m.Set("seed", std::to_string(c.seed));
  m.Set("generator", "sdhcal-sim");
  m.Set("model", c.model);
  m.Set("beam_x_cm", FormatDouble(c.beam_x_cm.value_or(0.5 * g.WidthX())));
  m.Set("beam_y_cm", FormatDouble(c.beam_y_cm.value_or(0.5 * g.WidthY())));
  m.Set("beam_sigma_cm", FormatDouble(c.beam_sigma_cm));
  m.Set("beam_theta_deg", FormatDouble(c.beam_theta_deg));
  m.Set("beam_phi_deg", FormatDouble(c.beam_phi_deg));
  m.Set("front_absorber_layers", std::to_string(c.front_absorber_layers));
  m.Set("efficiency", FormatDouble(c.efficiency));
  m.Set("layer_efficiency", FormatLayerEfficiencies(c.layer_efficiency));
  m.Set("dead_asics", FormatDeadAsics(c.dead_asics));
  m.Set("mip_multiplicity", FormatDouble(c.mip_multiplicity));
  m.Set("noise_hits_per_event", FormatDouble(c.noise_hits_per_event));
  m.Set("charge_mean_pc", FormatDouble(c.charge_mean_pc));
  m.Set("polya_shape", FormatDouble(c.polya_shape));
  m.Set("multiplicity_scale", FormatDouble(c.multiplicity_scale));
  m.Set("pt_scale", FormatDouble(c.pt_scale));
  m.Set("em_track_length_scale", FormatDouble(c.em_track_length_scale));
  m.Set("induction_width_cm", FormatDouble(digitizer_->induction_width_cm()));
  m.Set("layers", std::to_string(g.n_layers));
  m.Set("layer_pitch_cm", FormatDouble(g.layer_pitch_cm));
  m.Set("pads_x", std::to_string(g.n_pads_x));
  m.Set("pads_y", std::to_string(g.n_pads_y));
  m.Set("pad_pitch_cm", FormatDouble(g.pad_pitch_cm));
  m.Set("asic_pads", std::to_string(g.asic_pads));
  m.Set("absorber_cm", FormatDouble(g.absorber_cm));
  m.Set("lambda_i_cm", FormatDouble(g.lambda_i_cm));
  m.Set("x0_cm", FormatDouble(g.x0_cm));
  m.Set("thresholds_pc", FormatDouble(g.thresholds_pc[0]) + "," + FormatDouble(g.thresholds_pc[1]) +
                             "," + FormatDouble(g.thresholds_pc[2]));
  return m;
}

}  // namespace sdhcal
