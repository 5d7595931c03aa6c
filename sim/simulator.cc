#include "sim/simulator.h"

#include <cmath>
#include <stdexcept>

#include "core/config_check.h"
#include "sim/cascade.h"
#include "core/config_text.h"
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

sim::CascadeModel ModelFor(const CascadeTuning& c) {
  sim::CascadeModel m = sim::ModelByName(c.model);
  m.multiplicity_a *= c.multiplicity_scale;
  m.multiplicity_b *= c.multiplicity_scale;
  m.multiplicity_c *= c.multiplicity_scale;
  m.mean_pt_gev *= c.pt_scale;
  m.nucleon_elastic_ratio *= c.elastic_scale;
  m.pion_elastic_ratio *= c.elastic_scale;
  m.quasi_elastic_probability *= c.elastic_scale;
  m.photonuclear.enabled = c.photonuclear;
  return m;
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("simulation settings: " + what);
}

}  // namespace

SimConfig SimConfigForModel(const std::string& model) {
  sim::ModelByName(model);  // throws for an unknown name, listing the known ones
  SimConfig c;
  c.cascade.model = model;
  if (model == "simdigital") {
    c.cascade.em_track_length_scale = 0.56;
    c.cascade.em_moliere_scale = 1.3;
    c.digitizer.charge_mean_pc = 5.3;
    c.digitizer.polya_shape = 2.3;
    c.digitizer.mip_multiplicity = 1.7;
    c.digitizer.beam_gain_loss = 0.0;
  }
  return c;
}

SimScratch::SimScratch() : digitizer(std::make_unique<sim::DigitizerScratch>()) {}
SimScratch::~SimScratch() = default;

// Every numeric setting has a finite range: NaN or ±inf would reach the digitiser's pad
// indices, and huge values would overflow them or run for ever.
void SimConfig::Validate(const Geometry& geometry) const {
  const RangeCheck r("simulation settings");
  const double mass = sim::Mass(ParseParticle(beam.particle));
  r.AboveUpTo(beam.energy_gev, mass, 10000,
              "beam.energy_gev (--energy, above the particle mass " + FormatDouble(mass) + " GeV)");
  // The spot may miss the detector (an empty run), but stays within 10 m of it.
  const double reach = 1000;
  if (beam.x_cm) r.Closed(*beam.x_cm, -reach, geometry.WidthX() + reach, "beam.x_cm (--beam_x)");
  if (beam.y_cm) r.Closed(*beam.y_cm, -reach, geometry.WidthY() + reach, "beam.y_cm (--beam_y)");
  r.Closed(beam.sigma_cm, 0, 100, "beam.sigma_cm (--beam_sigma)");
  Require(std::isfinite(beam.theta_deg) && std::fabs(beam.theta_deg) < 90.0,
          "beam.theta_deg (--beam_theta_deg) must be in (-90, 90) degrees, got " +
              FormatDouble(beam.theta_deg));
  r.Closed(beam.phi_deg, -360, 360, "beam.phi_deg (--beam_phi_deg)");
  r.Int(beam.front_absorber_layers, 0, 10, "beam.front_absorber_layers (--front_absorber_layers)");
  sim::ModelByName(cascade.model);  // throws for an unknown model, listing the known ones
  r.AboveUpTo(cascade.multiplicity_scale, 0, 10,
              "cascade.multiplicity_scale (--multiplicity_scale)");
  r.AboveUpTo(cascade.pt_scale, 0, 10, "cascade.pt_scale (--pt_scale)");
  r.Closed(cascade.elastic_scale, 0, 10, "cascade.elastic_scale (--elastic_scale)");
  r.AboveUpTo(cascade.em_track_length_scale, 0, 10,
              "cascade.em_track_length_scale (--em_scale)");
  r.AboveUpTo(cascade.em_moliere_scale, 0, 10, "cascade.em_moliere_scale (--em_moliere_scale)");
  const sim::DigitizerConfig& d = digitizer;
  r.Closed(d.efficiency, 0, 1, "digitizer.efficiency (--efficiency)");
  r.AboveUpTo(d.charge_mean_pc, 0, 1000, "digitizer.charge_mean_pc (--charge_mean_pc)");
  r.AboveUpTo(d.polya_shape, 0, 100, "digitizer.polya_shape (--polya_shape)");
  r.Closed(d.beam_gain_loss, 0, 0.95, "digitizer.beam_gain_loss (--beam_gain_loss)");
  r.AboveUpTo(d.beam_gain_radius_cm, 0, 1000, "digitizer.beam_gain_radius_cm (--beam_gain_radius_cm)");
  r.Closed(d.noise_hits_per_event, 0, 10000, "digitizer.noise_hits_per_event (--noise_hits)");
  r.Closed(d.mip_multiplicity, 1, 10, "digitizer.mip_multiplicity (--mip_multiplicity)");
  r.Closed(d.ionisation_exponent, 0, 5, "digitizer.ionisation_exponent");
  r.Closed(d.max_charge_factor, 1, 1000, "digitizer.max_charge_factor");
  r.Closed(d.pad_gap_cm, 0, 0.5 * geometry.pad_pitch_cm, "digitizer.pad_gap_cm");
  r.AboveUpTo(d.min_fraction, 0, 0.5, "digitizer.min_fraction");
  r.Int(d.table_cells, 1, 1024, "digitizer.table_cells");
  for (const auto& [k, e] : d.layer_efficiency) {
    Require(k >= 0 && k < geometry.n_layers && e >= 0 && e <= 1,
            "digitizer.layer_efficiency (--layer_efficiency): " + std::to_string(k) + ":" +
                FormatDouble(e) + " needs a layer in 0 … " +
                std::to_string(geometry.n_layers - 1) + " and an efficiency in [0, 1]");
  }
  spill.Validate();
  for (const auto& [k, a] : d.dead_asics) {
    Require(k >= 0 && k < geometry.n_layers && a >= 0 && a < geometry.AsicsPerLayer(),
            "digitizer.dead_asics (--dead_asics): " + std::to_string(k) + ":" +
                std::to_string(a) + " is outside the detector (layers 0 … " +
                std::to_string(geometry.n_layers - 1) + ", ASICs 0 … " +
                std::to_string(geometry.AsicsPerLayer() - 1) + ")");
  }
}

Simulator::Simulator(const SimConfig& config, const Geometry& geometry)
    : config_(config), geometry_(geometry) {
  geometry.Validate();
  config.Validate(geometry);
  const sim::Species s = ParseParticle(config.beam.particle);
  primary_ = static_cast<int>(s);
  primary_mass_ = sim::Mass(s);
  sim::EmShowerConfig em;
  em.track_length_scale = config.cascade.em_track_length_scale;
  em.moliere_scale = config.cascade.em_moliere_scale;
  em.z_front_cm = -config.beam.front_absorber_layers * geometry.layer_pitch_cm;
  cascade_ = std::make_unique<sim::Cascade>(ModelFor(config.cascade), em, MaterialFor(geometry),
                                            geometry);
  sim::DigitizerConfig dc = config.digitizer;
  dc.beam_axis_x_cm = config.beam.x_cm;  // unset: the detector centre, as the beam's
  dc.beam_axis_y_cm = config.beam.y_cm;
  digitizer_ = std::make_unique<sim::Digitizer>(dc, geometry);
}

Simulator::~Simulator() = default;

void Simulator::Generate(uint64_t event_number, SimEvent* out) const {
  thread_local SimScratch scratch;
  Generate(event_number, out, &scratch);
}

void Simulator::Generate(uint64_t event_number, SimEvent* out, SimScratch* scratch) const {
  Rng rng(config_.seed, event_number);
  const double bx = config_.beam.x_cm.value_or(0.5 * geometry_.WidthX());
  const double by = config_.beam.y_cm.value_or(0.5 * geometry_.WidthY());
  sim::Vec3 pos{bx + config_.beam.sigma_cm * rng.Normal(),
                by + config_.beam.sigma_cm * rng.Normal(),
                -config_.beam.front_absorber_layers * geometry_.layer_pitch_cm};
  const double th = config_.beam.theta_deg * kDegree, ph = config_.beam.phi_deg * kDegree;
  const sim::Vec3 dir{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};

  auto& crossings = scratch->crossings;
  auto& drafts = scratch->drafts;
  crossings.clear();
  drafts.clear();
  sim::CascadeStats stats;
  cascade_->Run(static_cast<sim::Species>(primary_), config_.beam.energy_gev - primary_mass_, pos,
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
  double efficiency_factor = 1.0;
  out->event.time_ns.reset();
  if (config_.spill.enabled()) {
    const sim::SpillTime t = sim::SpillTimeOf(config_.spill, config_.seed, event_number);
    out->event.time_ns = t.time_ns;
    efficiency_factor = sim::SpillEfficiencyFactor(config_.spill, t.time_in_spill_s);
  }
  digitizer_->Digitize(crossings, rng, scratch->digitizer.get(), &out->event.hits,
                       efficiency_factor);
  out->em_energy_gev = stats.em_energy_gev;
  out->first_interaction_z_cm = stats.first_interaction_z_cm;
  out->photonuclear_interactions = stats.photonuclear;
  out->beam_x_cm = pos.x;
  out->beam_y_cm = pos.y;
}

RunMetadata Simulator::Metadata() const {
  const SimConfig& c = config_;
  const Geometry& g = geometry_;
  RunMetadata m;
  m.Set("run", std::to_string(c.run));
  m.Set("particle", c.beam.particle);
  m.Set("energy_gev", FormatDouble(c.beam.energy_gev));
  m.Set("seed", std::to_string(c.seed));
  m.Set("generator", "sdhcal-sim");
  m.Set("model", c.cascade.model);
  m.Set("beam_x_cm", FormatDouble(c.beam.x_cm.value_or(0.5 * g.WidthX())));
  m.Set("beam_y_cm", FormatDouble(c.beam.y_cm.value_or(0.5 * g.WidthY())));
  m.Set("beam_sigma_cm", FormatDouble(c.beam.sigma_cm));
  m.Set("beam_theta_deg", FormatDouble(c.beam.theta_deg));
  m.Set("beam_phi_deg", FormatDouble(c.beam.phi_deg));
  m.Set("front_absorber_layers", std::to_string(c.beam.front_absorber_layers));
  m.Set("efficiency", FormatDouble(c.digitizer.efficiency));
  m.Set("layer_efficiency", FormatLayerEfficiencies(c.digitizer.layer_efficiency));
  m.Set("dead_asics", FormatDeadAsics(c.digitizer.dead_asics));
  m.Set("mip_multiplicity", FormatDouble(c.digitizer.mip_multiplicity));
  m.Set("noise_hits_per_event", FormatDouble(c.digitizer.noise_hits_per_event));
  m.Set("charge_mean_pc", FormatDouble(c.digitizer.charge_mean_pc));
  m.Set("polya_shape", FormatDouble(c.digitizer.polya_shape));
  m.Set("beam_gain_loss", FormatDouble(c.digitizer.beam_gain_loss));
  m.Set("beam_gain_radius_cm", FormatDouble(c.digitizer.beam_gain_radius_cm));
  m.Set("multiplicity_scale", FormatDouble(c.cascade.multiplicity_scale));
  m.Set("pt_scale", FormatDouble(c.cascade.pt_scale));
  m.Set("elastic_scale", FormatDouble(c.cascade.elastic_scale));
  m.Set("em_track_length_scale", FormatDouble(c.cascade.em_track_length_scale));
  m.Set("em_moliere_scale", FormatDouble(c.cascade.em_moliere_scale));
  m.Set("photonuclear", c.cascade.photonuclear ? "true" : "false");
  if (c.spill.enabled()) {  // absent otherwise, so that runs without spills keep their bytes
    m.Set("spill_length_s", FormatDouble(c.spill.length_s));
    m.Set("spill_particles", std::to_string(c.spill.particles));
    m.Set("spill_gap_s", FormatDouble(c.spill.gap_s));
    m.Set("spill_efficiency_loss", FormatDouble(c.spill.efficiency_loss));
    m.Set("spill_loss_time_s", FormatDouble(c.spill.loss_time_s));
  }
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
