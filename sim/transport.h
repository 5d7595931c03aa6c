// Charged-particle transport through the absorber stack: straight steps from gap to gap in
// a homogenised medium (2 cm of steel per 2.6131 cm layer pitch), Bethe–Bloch energy loss
// from CSDA range tables, Highland multiple scattering, and exponential inelastic
// interactions. Positions in cm (x, y in the pad frame, z along the beam, gap k at z = k ·
// pitch); the material lies between the front face (gap 0, or passive planes before it)
// and the last gap.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "sim/crossing.h"
#include "sim/materials.h"
#include "core/random.h"
#include "sim/vec3.h"

namespace sdhcal::sim {

enum class Fate { kStopped, kInteracted, kEscaped };

struct TransportContext {
  const Geometry* geometry = nullptr;
  const Material* material = nullptr;
  const RangeTable* range = nullptr;  ///< table of the particle's mass
  double lambda_cm = 0;               ///< inelastic length in steel; <= 0 disables interactions
  bool multiple_scattering = true;
  /// The particle is abandoned this far outside the pad area in x or y, cm.
  double lateral_margin_cm = 30.0;
  /// Cap on the path-length factor 1/|cos θ| of the gas ionisation.
  double max_path_factor = 5.0;
  /// Front face of the absorber, cm (≤ 0): material also lies between it and gap 0, and the
  /// planes k < 0 in it are passive (no crossings).
  double z_front_cm = 0.0;
};

struct TransportResult {
  Fate fate = Fate::kEscaped;
  Vec3 end;            ///< where the particle stopped, interacted or left, cm
  Vec3 dir;            ///< direction there
  double kinetic_gev = 0;  ///< kinetic energy there (0 when stopped)
  int first_layer = -1, last_layer = -1;  ///< gaps crossed, -1 when none
  int crossings = 0;
};

/// Steps one singly charged particle from `pos` along unit vector `dir` with kinetic energy
/// `kinetic_gev` until it stops, interacts or leaves, appending its gap crossings (labelled
/// `segment`). A particle starting exactly on a gap plane does not cross that gap.
TransportResult TransportCharged(const TransportContext& ctx, Vec3 pos, Vec3 dir,
                                 double kinetic_gev, int32_t segment, Rng& rng,
                                 std::vector<GapCrossing>* crossings);

/// Index of the next gap plane strictly ahead of z along direction dz (may be outside the
/// detector: −1 or n_layers); INT32_MIN when dz == 0.
int NextPlane(double z, double dz, double pitch);

}  // namespace sdhcal::sim
