// `sdhcal simulate`: generates a beam run with the fast simulation (sim/), writing hits with
// the truth `segment` column (.csv or .h5) and optionally the truth segments (SPEC §6–§8).
// Events are simulated in parallel batches and written in event order, so the output is
// byte-identical for any --threads.
#include <gflags/gflags.h>

#include "core/config_text.h"
#include "sim/simulator.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace {
const sdhcal::SimConfig kSim;  // the defaults of every flag below
const sdhcal::app::SimulateOptions kSimulate;
}  // namespace

DEFINE_string(particle, kSim.beam.particle.c_str(),
              "Beam particle: pi-, pi+, e-, mu-, mu+ or proton");
DEFINE_double(energy, kSim.beam.energy_gev, "Beam energy (total), GeV");
DEFINE_uint64(first_event, kSimulate.first_event,
              "Number of the first event (events are numbered consecutively)");
DEFINE_int64(run, kSim.run, "Run number written to the events and the metadata");
DEFINE_double(efficiency, kSim.digitizer.efficiency,
              "GRPC detection efficiency of a MIP, every layer");
DEFINE_string(layer_efficiency, "", "Per-layer efficiency overrides K:E,... (layer 0-based)");
DEFINE_double(beam_x, 0.0, "Beam spot centre x, cm (default: detector centre)");
DEFINE_double(beam_y, 0.0, "Beam spot centre y, cm (default: detector centre)");
DEFINE_double(beam_sigma, kSim.beam.sigma_cm, "Beam spot RMS in x and y, cm");
DEFINE_double(beam_theta_deg, kSim.beam.theta_deg, "Beam polar angle to the z axis, degrees");
DEFINE_double(beam_phi_deg, kSim.beam.phi_deg, "Beam azimuth in the (x, y) plane, degrees");
DEFINE_int32(front_absorber_layers, kSim.beam.front_absorber_layers,
             "Layers of absorber in front of layer 0; the beam starts at z = -N * layer pitch "
             "(0 ... 10; 1 as in the Geant4 + SimDigital reference)");
DEFINE_string(model, kSim.cascade.model.c_str(),
              "Named model: baseline (follows the SDHCAL's 2012 beam data), simdigital (tuned to the "
              "Geant4 + SimDigital reference), high_multiplicity, high_pt (variations of baseline); "
              "it sets the defaults of the digitiser and EM settings below, which a given flag overrides");
DEFINE_double(mip_multiplicity, kSim.digitizer.mip_multiplicity,
              "Mean pads fired by a perpendicular MIP (tunes induction)");
DEFINE_double(noise_hits, kSim.digitizer.noise_hits_per_event,
              "Mean random noise hits per event");
DEFINE_double(charge_mean_pc, kSim.digitizer.charge_mean_pc, "Mean avalanche charge of one MIP, pC");
DEFINE_double(polya_shape, kSim.digitizer.polya_shape,
              "Polya (gamma) shape of the avalanche charge");
DEFINE_double(beam_gain_loss, kSim.digitizer.beam_gain_loss,
              "Gain loss under the beam: the mean avalanche charge is multiplied by "
              "1 - loss * exp(-r / --beam_gain_radius_cm), r the distance from the beam axis (0 ... 0.95)");
DEFINE_double(beam_gain_radius_cm, kSim.digitizer.beam_gain_radius_cm,
              "Radius of the gain loss under the beam, cm");
DEFINE_double(multiplicity_scale, kSim.cascade.multiplicity_scale,
              "Scales the model's secondary-meson multiplicity");
DEFINE_double(pt_scale, kSim.cascade.pt_scale, "Scales the model's mean transverse momentum");
DEFINE_double(elastic_scale, kSim.cascade.elastic_scale,
              "Scales the model's hadron-nucleus elastic and quasi-elastic rates (0 ... 10; 0 = none)");
DEFINE_double(em_scale, kSim.cascade.em_track_length_scale,
              "Charged track length of EM showers, in units of E/E_c X0");
DEFINE_double(em_moliere_scale, kSim.cascade.em_moliere_scale,
              "Molière radius of the EM showers' lateral profile, in units of iron's (0 ... 10)");
DEFINE_double(spill_length_s, kSim.spill.length_s,
              "Simulate the run as beam spills of this length, s (0 = no spills: events carry no "
              "time; docs/SIMULATION.md, \"Spills\")");
DEFINE_int64(spill_particles, kSim.spill.particles, "Triggers per spill (with --spill_length_s)");
DEFINE_double(spill_gap_s, kSim.spill.gap_s, "Beam-off time between spills, s (> 5)");
DEFINE_double(spill_efficiency_loss, kSim.spill.efficiency_loss,
              "Relative loss of the pad efficiency at the end of a spill (0 ... 0.9)");
DEFINE_double(spill_loss_time_s, kSim.spill.loss_time_s,
              "Time constant of a saturating efficiency loss, s (0 = linear in the time in spill)");
DEFINE_bool(photonuclear, kSim.cascade.photonuclear,
            "Photonuclear interactions of the EM showers' photons (hadrons, hence track "
            "segments, in electron showers; docs/SIMULATION.md); false gives the events of "
            "the simulation without them, byte for byte");

namespace sdhcal::tools {
namespace {

bool IsDefault(const char* flag) {
  gflags::CommandLineFlagInfo info;
  return gflags::GetCommandLineFlagInfo(flag, &info) && info.is_default;
}

SimConfig SimConfigFromFlags() {
  // The model sets the defaults of its own settings (SimConfigForModel); the flags' defaults
  // are the baseline's, so a flag overrides the model only when it is given.
  SimConfig c = SimConfigForModel(FLAGS_model);
  const auto model_setting = [](const char* flag, double value, double* field) {
    if (!IsDefault(flag)) *field = value;
  };
  c.beam.particle = FLAGS_particle;
  c.beam.energy_gev = FLAGS_energy;
  if (!IsDefault("beam_x")) c.beam.x_cm = FLAGS_beam_x;
  if (!IsDefault("beam_y")) c.beam.y_cm = FLAGS_beam_y;
  c.beam.sigma_cm = FLAGS_beam_sigma;
  c.beam.theta_deg = FLAGS_beam_theta_deg;
  c.beam.phi_deg = FLAGS_beam_phi_deg;
  c.beam.front_absorber_layers = FLAGS_front_absorber_layers;
  c.digitizer.efficiency = FLAGS_efficiency;
  c.digitizer.layer_efficiency = ParseLayerEfficiencies(FLAGS_layer_efficiency);
  c.digitizer.dead_asics = ParseDeadAsics(FLAGS_dead_asics);
  model_setting("mip_multiplicity", FLAGS_mip_multiplicity, &c.digitizer.mip_multiplicity);
  c.digitizer.noise_hits_per_event = FLAGS_noise_hits;
  model_setting("charge_mean_pc", FLAGS_charge_mean_pc, &c.digitizer.charge_mean_pc);
  model_setting("polya_shape", FLAGS_polya_shape, &c.digitizer.polya_shape);
  model_setting("beam_gain_loss", FLAGS_beam_gain_loss, &c.digitizer.beam_gain_loss);
  model_setting("beam_gain_radius_cm", FLAGS_beam_gain_radius_cm, &c.digitizer.beam_gain_radius_cm);
  c.cascade.multiplicity_scale = FLAGS_multiplicity_scale;
  c.cascade.pt_scale = FLAGS_pt_scale;
  c.cascade.elastic_scale = FLAGS_elastic_scale;
  model_setting("em_scale", FLAGS_em_scale, &c.cascade.em_track_length_scale);
  model_setting("em_moliere_scale", FLAGS_em_moliere_scale, &c.cascade.em_moliere_scale);
  c.cascade.photonuclear = FLAGS_photonuclear;
  c.spill.length_s = FLAGS_spill_length_s;
  c.spill.particles = FLAGS_spill_particles;
  c.spill.gap_s = FLAGS_spill_gap_s;
  c.spill.efficiency_loss = FLAGS_spill_efficiency_loss;
  c.spill.loss_time_s = FLAGS_spill_loss_time_s;
  c.seed = FLAGS_seed;
  c.run = FLAGS_run;
  return c;
}

SimulateOptions SimulateOptionsFromFlags() {
  RequireFlag("output", FLAGS_output);
  SimulateOptions o;
  o.sim = SimConfigFromFlags();
  o.geometry = GeometryFromFlags();
  o.events = FLAGS_events;
  o.first_event = FLAGS_first_event;
  o.output = FLAGS_output;
  o.truth = FLAGS_truth;
  o.threads = FLAGS_threads;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "simulate",
    .summary = "simulate a beam run (pi-, e-, mu-) with truth",
    .usage = "sdhcal simulate --particle=pi-|e-|mu- --energy=GEV --events=N --seed=S "
             "--output=FILE(.csv|.h5)\n    [--truth=SEGMENTS.csv] [--efficiency=0.96] "
             "[--layer_efficiency=K:E,...] [--dead_asics=K:A,...]\n    [--beam_x=CM --beam_y=CM "
             "--beam_sigma=CM] [--beam_theta_deg=D --beam_phi_deg=D] [--model=NAME] [--photonuclear=false]\n    "
             "[--spill_length_s=S --spill_particles=N --spill_gap_s=S --spill_efficiency_loss=L]"
             " [--threads=N]",
    .flags = Flags({{"particle", "energy", "events", "first_event", "seed", "run", "output",
                     "truth", "efficiency", "layer_efficiency", "dead_asics", "beam_x", "beam_y",
                     "beam_sigma", "beam_theta_deg", "beam_phi_deg", "front_absorber_layers", "model", "mip_multiplicity",
                     "noise_hits", "charge_mean_pc", "polya_shape", "beam_gain_loss", "beam_gain_radius_cm", "multiplicity_scale",
                     "pt_scale", "elastic_scale", "em_scale", "em_moliere_scale", "photonuclear", "spill_length_s", "spill_particles",
                     "spill_gap_s", "spill_efficiency_loss", "spill_loss_time_s", "threads"},
                    kGeometryFlags, kProgressFlags}),
    .recorded_when_given = {"spill_length_s", "spill_particles", "spill_gap_s",
                            "spill_efficiency_loss", "spill_loss_time_s"},
    .run =
        [] {
          const ProgressOptions progress = ProgressOptionsFromFlags();
          Simulate(SimulateOptionsFromFlags(), progress);
          return 0;
        },
    .order = 10,
});

}  // namespace sdhcal::tools
