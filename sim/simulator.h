// The SDHCAL fast simulation (SPEC §6): one beam particle per event through the hadronic
// cascade or EM shower, the GRPC digitiser, and the truth segments.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "core/truth.h"
#include "sim/digitizer.h"
#include "sim/spill.h"

namespace sdhcal {

namespace sim {
class Cascade;
struct GapCrossing;
struct SegmentDraft;
}  // namespace sim

/// The beam: particle, energy, and a Gaussian spot at the absorber's front face with
/// direction (θ, φ) from the z axis.
struct BeamConfig {
  std::string particle = "pi-";  ///< "pi-", "pi+", "e-", "mu-", "mu+" or "proton"
  double energy_gev = 10.0;      ///< beam energy (total energy), GeV
  std::optional<double> x_cm;    ///< spot centre x, cm; unset = detector centre
  std::optional<double> y_cm;    ///< spot centre y, cm; unset = detector centre
  double sigma_cm = 1.0;         ///< spot RMS in x and y, cm
  double theta_deg = 0.0;        ///< polar angle of the beam to z, degrees
  double phi_deg = 0.0;          ///< azimuth of the beam in the (x, y) plane, degrees
  /// Layers of absorber (each one layer pitch deep, 2 cm of steel) in front of gap 0: the
  /// beam starts at z = −front_absorber_layers · pitch. 1 as in the Geant4 + SimDigital
  /// reference, whose gun sits one pitch before the first gap (docs/SIMULATION.md).
  int front_absorber_layers = 1;
};

/// Tuning of the hadronic cascade and the EM showers.
struct CascadeTuning {
  std::string model = "baseline";       ///< named cascade parameter set (sim/cascade_model.h)
  double multiplicity_scale = 1.0;      ///< multiplies the model's secondary-meson multiplicity
  double pt_scale = 1.0;                ///< multiplies the model's mean transverse momentum
  /// Multiplies the model's hadron–nucleus elastic and quasi-elastic rates (0 = none).
  double elastic_scale = 1.0;
  /// The EM showers' charged track length (sim::EmShowerConfig::track_length_scale) and the
  /// Molière radius of their lateral profile in units of iron's: 0.7 and 2.0 give the hit
  /// count and density of the 80 GeV showers of run 715480 together with the digitiser's
  /// settings; "simdigital" keeps 0.56 and 1.3, tuned to the Geant4 + SimDigital reference.
  double em_track_length_scale = 0.7;
  double em_moliere_scale = 2.0;
  /// Photonuclear interactions of the EM showers' photons, with the rates of
  /// sim::PhotonuclearModel (Rossi's photon track length × the γA cross-section; cited in
  /// sim/cascade_model.h). false gives the events of the toolkit before the model, bit for bit.
  bool photonuclear = true;
};

/// Every setting of a simulated run, one struct per part as RecoConfig has one per stage.
/// Defaults are the SDHCAL 2012 beam-test conditions.
struct SimConfig {
  BeamConfig beam;
  sim::DigitizerConfig digitizer;  ///< GRPC digitisation (SPEC §6)
  CascadeTuning cascade;
  sim::SpillConfig spill;  ///< off by default: events without times, efficiency constant
  uint64_t seed = 1;  ///< run seed; event n is seeded from (seed, n)
  int64_t run = 1;    ///< run number written to the events and the metadata

  /// Throws std::invalid_argument naming the setting (field and flag of `sdhcal simulate`)
  /// and its valid range: a known particle above its mass, |θ| < 90°, a known model,
  /// positive scales, efficiencies in [0, 1], layers and ASICs inside `geometry`.
  void Validate(const Geometry& geometry) const;
};

/// The defaults of a named model (sim::ModelNames()): "baseline" is SimConfig{} (the
/// settings that follow the SDHCAL's 2012 beam data: run 715480 and the logbook's hit
/// counts); "simdigital" has the cascade, EM and digitiser settings tuned to the Geant4 +
/// SimDigital reference (no gain loss under the beam, SimDigital's Polya shape); the
/// variations of the cascade ("high_multiplicity", "high_pt") keep the baseline's digitiser.
/// Throws std::invalid_argument for an unknown name.
SimConfig SimConfigForModel(const std::string& model);

/// One simulated event with its truth.
struct SimEvent {
  Event event;                         ///< hits sorted by (k, j, i), unique per pad
  std::vector<TruthSegment> segments;  ///< ids 0 … n−1 = Hit::segment
  double em_energy_gev = 0;            ///< energy given to EM showers (π0 photons, the e−)
  double first_interaction_z_cm = -1;  ///< primary's first inelastic interaction, −1 if none
  int photonuclear_interactions = 0;   ///< γA interactions in the event's EM showers
  double beam_x_cm = 0, beam_y_cm = 0; ///< where the primary entered at z = 0
};

/// Per-thread scratch buffers for Simulator::Generate (about 10 MB: one cell per pad).
class SimScratch {
 public:
  SimScratch();
  ~SimScratch();

 private:
  friend class Simulator;
  std::unique_ptr<sim::DigitizerScratch> digitizer;
  std::vector<sim::GapCrossing> crossings;
  std::vector<sim::SegmentDraft> drafts;
  std::vector<int32_t> renumber;
};

class Simulator {
 public:
  /// Validates the configuration (throws std::invalid_argument naming the bad setting) and
  /// builds the tables (range tables, induction profile solved for mip_multiplicity).
  Simulator(const SimConfig& config, const Geometry& geometry);
  ~Simulator();

  /// Simulates event `event_number` into *out. Deterministic in (seed, event_number),
  /// independent of any other event; thread-safe (const, scratch per thread).
  void Generate(uint64_t event_number, SimEvent* out) const;
  /// The same with caller-owned scratch (one per thread).
  void Generate(uint64_t event_number, SimEvent* out, SimScratch* scratch) const;

  /// Run metadata: run, particle, energy_gev, seed first, then every setting (geometry
  /// included) and derived values (induction_width_cm).
  RunMetadata Metadata() const;

  const SimConfig& config() const { return config_; }
  const Geometry& geometry() const { return geometry_; }
  const sim::Digitizer& digitizer() const { return *digitizer_; }
  const sim::Cascade& cascade() const { return *cascade_; }

 private:
  SimConfig config_;
  Geometry geometry_;
  int primary_ = 0;  // sim::Species
  double primary_mass_ = 0;
  std::unique_ptr<sim::Cascade> cascade_;
  std::unique_ptr<sim::Digitizer> digitizer_;
};

}  // namespace sdhcal
