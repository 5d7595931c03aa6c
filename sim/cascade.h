// The fast hadronic cascade: follows the beam particle and every secondary through the
// absorber stack, producing gap crossings (for the digitiser) and truth segments.
// Energies in GeV, positions in cm (see transport.h for the frame).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "sim/cascade_model.h"
#include "sim/crossing.h"
#include "sim/em_shower.h"
#include "sim/materials.h"
#include "core/random.h"
#include "sim/transport.h"
#include "sim/vec3.h"

namespace sdhcal::sim {

enum class Species : uint8_t {
  kPiPlus, kPiMinus, kPi0, kProton, kNeutron, kPhoton, kElectron, kMuMinus, kMuPlus
};

/// PDG code, mass (GeV) and charge of a species.
int Pdg(Species s);
double Mass(Species s);
int Charge(Species s);

/// A truth segment before numbering: one per charged particle, one per EM sub-shower.
struct SegmentDraft {
  int pdg = 0;
  double energy_gev = 0;  ///< total energy at the start
  Vec3 start, end;
  int first_layer = -1, last_layer = -1;
  int crossings = 0;
};

/// Per-event cascade summary (truth beyond the segments).
struct CascadeStats {
  double em_energy_gev = 0;             ///< energy given to EM showers (π0 photons, e−)
  double first_interaction_z_cm = -1;   ///< primary's first inelastic interaction, −1 if none
  double escaped_gev = 0;               ///< kinetic energy carried out of the stack
  int particles = 0;                    ///< particles followed
  int photonuclear = 0;                 ///< photonuclear interactions in the EM showers
  double photonuclear_gev = 0;          ///< photon energy they took, GeV
};

class Cascade {
 public:
  Cascade(const CascadeModel& model, const EmShowerConfig& em, const Material& material,
          const Geometry& geometry);

  /// Simulates one primary of kinetic energy `kinetic_gev` starting at `pos` (on gap 0 when
  /// pos.z == 0, which it then crosses) along unit vector `dir`. Appends crossings grouped by
  /// segment (crossing.segment indexes *segments) and the segment drafts.
  void Run(Species primary, double kinetic_gev, const Vec3& pos, const Vec3& dir, Rng& rng,
           std::vector<GapCrossing>* crossings, std::vector<SegmentDraft>* segments,
           CascadeStats* stats) const;

  const RangeTable& range_table(Species s) const;
  const CascadeModel& model() const { return model_; }

 private:
  struct Particle {
    Species species;
    double kinetic_gev;
    Vec3 pos, dir;
  };
  // Where one particle's results go.
  struct Output {
    std::vector<GapCrossing>* crossings;
    std::vector<SegmentDraft>* segments;
    CascadeStats* stats;
    int* followed;  // particles followed so far in the event (capped by max_particles)
  };
  // Follows every particle of *stack (and their secondaries) with `rng`; the first one
  // popped is the beam particle when `primary_first`.
  void Drain(std::vector<Particle>* stack, bool primary_first, Rng& rng,
             const Output& out) const;
  // One particle of the stack, by kind: charged hadrons and muons are transported (and may
  // interact), neutrons interact or leave sparse hits, photons convert into an EM shower,
  // electrons shower at once, π0 decay into two photons.
  void FollowCharged(const Particle& p, bool primary, Rng& rng, std::vector<Particle>* stack,
                     const Output& out) const;
  void FollowNeutron(const Particle& p, Rng& rng, std::vector<Particle>* stack,
                     const Output& out) const;
  void FollowPhoton(const Particle& p, Rng& rng, const Output& out) const;
  void FollowElectron(const Particle& p, bool primary, Rng& rng, const Output& out) const;
  // Photonuclear interactions of the photons of the EM shower just generated (energy, start,
  // direction, profile in `shower`), with their hadrons followed to the end. Draws from its
  // own generator, seeded from a copy of `rng` (which it leaves untouched), so that a shower
  // without an interaction leaves the event exactly as without the model.
  void Photonuclear(double energy_gev, const Vec3& start, const Vec3& dir,
                    const EmShowerSummary& shower, const Rng& rng, const Output& out) const;
  void DecayPi0(const Particle& p, Rng& rng, std::vector<Particle>* stack) const;
  void Interact(Species projectile, double kinetic_gev, const Vec3& pos, const Vec3& dir,
                Rng& rng, std::vector<Particle>* stack) const;
  void SparseNeutronHits(const Vec3& pos, Rng& rng, std::vector<GapCrossing>* crossings,
                         std::vector<SegmentDraft>* segments) const;
  bool Inside(const Vec3& p) const;
  /// Direction after a hadron–nucleus elastic scattering of a particle of momentum p (GeV).
  Vec3 ElasticDirection(const Vec3& dir, double p_gev, Rng& rng) const;
  /// Quasi-free elastic scattering off one nucleon: updates the projectile's kinetic energy
  /// and direction and pushes the recoil nucleon; false (nothing changed) when the energy
  /// transfer is below the binding energy.
  bool QuasiElastic(Species projectile, double* kinetic_gev, Vec3* dir, const Vec3& pos, Rng& rng,
                    std::vector<Particle>* stack) const;

  CascadeModel model_;
  EmShowerConfig em_;
  Material material_;
  Geometry geometry_;
  RangeTable pion_, proton_, muon_;
};

}  // namespace sdhcal::sim
