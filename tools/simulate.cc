// `sdhcal simulate`: generates a beam run with the fast simulation (sim/), writing hits with
// the truth `segment` column (.csv or .h5) and optionally the truth segments (SPEC §6–§8).
// Events are simulated in parallel batches and written in event order, so the output is
// byte-identical for any --threads.
#include <gflags/gflags.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "io/hit_io.h"
#include "core/parallel.h"
#include "sim/config_text.h"
#include "sim/simulator.h"
#include "io/truth_csv.h"
#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_string(particle, "pi-", "Beam particle: pi-, pi+, e-, mu-, mu+ or proton");
DEFINE_double(energy, 10.0, "Beam energy (total), GeV");
DEFINE_uint64(first_event, 0, "Number of the first event (events are numbered consecutively)");
DEFINE_int64(run, 1, "Run number written to the events and the metadata");
DEFINE_double(efficiency, 0.96, "GRPC detection efficiency of a MIP, every layer");
DEFINE_string(layer_efficiency, "", "Per-layer efficiency overrides K:E,... (layer 0-based)");
DEFINE_double(beam_x, 0.0, "Beam spot centre x, cm (default: detector centre)");
DEFINE_double(beam_y, 0.0, "Beam spot centre y, cm (default: detector centre)");
DEFINE_double(beam_sigma, 1.0, "Beam spot RMS in x and y, cm");
DEFINE_double(beam_theta_deg, 0.0, "Beam polar angle to the z axis, degrees");
DEFINE_double(beam_phi_deg, 0.0, "Beam azimuth in the (x, y) plane, degrees");
DEFINE_int32(front_absorber_layers, 1,
             "Layers of absorber in front of layer 0; the beam starts at z = -N * layer pitch "
             "(0 ... 10; 1 as in the Geant4 + SimDigital reference)");
DEFINE_string(model, "baseline", "Cascade parameter set: baseline, high_multiplicity, high_pt");
DEFINE_double(mip_multiplicity, 1.7, "Mean pads fired by a perpendicular MIP (tunes induction)");
DEFINE_double(noise_hits, 1.0, "Mean random noise hits per event");
DEFINE_double(charge_mean_pc, 5.3, "Mean avalanche charge of one MIP, pC");
DEFINE_double(polya_shape, 2.3, "Polya (gamma) shape of the avalanche charge");
DEFINE_double(multiplicity_scale, 1.0, "Scales the model's secondary-meson multiplicity");
DEFINE_double(pt_scale, 1.0, "Scales the model's mean transverse momentum");
DEFINE_double(em_scale, 0.56, "Charged track length of EM showers, in units of E/E_c X0");

namespace sdhcal::tools {
namespace {

bool IsDefault(const char* flag) {
  gflags::CommandLineFlagInfo info;
  return gflags::GetCommandLineFlagInfo(flag, &info) && info.is_default;
}

SimConfig ConfigFromFlags() {
  SimConfig c;
  c.particle = FLAGS_particle;
  c.energy_gev = FLAGS_energy;
  c.seed = FLAGS_seed;
  c.run = FLAGS_run;
  if (!IsDefault("beam_x")) c.beam_x_cm = FLAGS_beam_x;
  if (!IsDefault("beam_y")) c.beam_y_cm = FLAGS_beam_y;
  c.beam_sigma_cm = FLAGS_beam_sigma;
  c.beam_theta_deg = FLAGS_beam_theta_deg;
  c.beam_phi_deg = FLAGS_beam_phi_deg;
  c.front_absorber_layers = FLAGS_front_absorber_layers;
  c.efficiency = FLAGS_efficiency;
  c.layer_efficiency = ParseLayerEfficiencies(FLAGS_layer_efficiency);
  c.dead_asics = ParseDeadAsics(FLAGS_dead_asics);
  c.model = FLAGS_model;
  c.mip_multiplicity = FLAGS_mip_multiplicity;
  c.noise_hits_per_event = FLAGS_noise_hits;
  c.charge_mean_pc = FLAGS_charge_mean_pc;
  c.polya_shape = FLAGS_polya_shape;
  c.multiplicity_scale = FLAGS_multiplicity_scale;
  c.pt_scale = FLAGS_pt_scale;
  c.em_track_length_scale = FLAGS_em_scale;
  return c;
}

int RunSimulate() {
  RequireFlag("output", FLAGS_output);
  if (FLAGS_events < 0) throw std::invalid_argument("--events must be >= 0");
  if (!IsHitFile(FLAGS_output)) {
    throw std::invalid_argument("--output must end in .csv or .h5: " + FLAGS_output);
  }
  if (!FLAGS_truth.empty() && FLAGS_truth == FLAGS_output) {
    throw std::invalid_argument("--truth and --output are the same file");
  }
  const Geometry geometry = GeometryFromFlags();
  const Simulator simulator(ConfigFromFlags(), geometry);
  RunMetadata metadata = simulator.Metadata();
  metadata.Set("events", std::to_string(FLAGS_events));
  metadata.Set("first_event", std::to_string(FLAGS_first_event));

  auto writer = CreateHitWriter(FLAGS_output, metadata, /*with_segment=*/true);
  std::unique_ptr<TruthWriter> truth;
  if (!FLAGS_truth.empty()) truth = std::make_unique<TruthWriter>(FLAGS_truth);

  const int threads = ResolveThreads(FLAGS_threads);
  const size_t total = static_cast<size_t>(FLAGS_events);
  const size_t batch = static_cast<size_t>(threads) * 256;
  std::vector<SimEvent> events(std::min(batch, std::max<size_t>(total, 1)));
  std::vector<SimScratch> scratch(threads);
  const bool progress = isatty(fileno(stderr));
  const auto t0 = std::chrono::steady_clock::now();
  uint64_t hits = 0;
  for (size_t done = 0; done < total;) {
    const size_t n = std::min(batch, total - done);
    ParallelFor(n, threads, [&](size_t index, int worker) {
      simulator.Generate(FLAGS_first_event + done + index, &events[index], &scratch[worker]);
    });
    for (size_t e = 0; e < n; ++e) {
      writer->Write(events[e].event);
      hits += events[e].event.hits.size();
      if (truth) {
        for (const TruthSegment& s : events[e].segments) truth->Write(s);
      }
    }
    done += n;
    if (progress) {
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\rsdhcal simulate: %zu / %zu events, %.0f events/s", done, total,
                   dt > 0 ? done / dt : 0.0);
    }
  }
  writer->Close();
  if (truth) truth->Close();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "%ssdhcal simulate: %zu events of %s at %s GeV, %llu hits, %.1f s -> %s\n",
               progress ? "\n" : "", total, FLAGS_particle.c_str(),
               FormatDouble(FLAGS_energy).c_str(), static_cast<unsigned long long>(hits), dt,
               FLAGS_output.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "simulate",
    .summary = "simulate a beam run (pi-, e-, mu-) with truth",
    .usage = "sdhcal simulate --particle=pi-|e-|mu- --energy=GEV --events=N --seed=S "
             "--output=FILE(.csv|.h5)\n    [--truth=SEGMENTS.csv] [--efficiency=0.96] "
             "[--layer_efficiency=K:E,...] [--dead_asics=K:A,...]\n    [--beam_x=CM --beam_y=CM "
             "--beam_sigma=CM] [--beam_theta_deg=D --beam_phi_deg=D] [--model=NAME] [--threads=N]",
    .flags = Flags({{"particle", "energy", "events", "first_event", "seed", "run", "output",
                     "truth", "efficiency", "layer_efficiency", "dead_asics", "beam_x", "beam_y",
                     "beam_sigma", "beam_theta_deg", "beam_phi_deg", "front_absorber_layers", "model", "mip_multiplicity",
                     "noise_hits", "charge_mean_pc", "polya_shape", "multiplicity_scale",
                     "pt_scale", "em_scale", "threads"},
                    kGeometryFlags}),
    .run = RunSimulate,
    .order = 10,
});

}  // namespace sdhcal::tools
