// Simulation truth: one segment per charged particle that crosses at least one gap, and one
// pseudo-segment per electromagnetic sub-shower (SPEC §6, §7).
#pragma once

#include <cstdint>

namespace sdhcal {

/// A truth segment. Ids are per event, 0-based and contiguous, and equal Hit::segment of
/// the hits whose charge they dominated. Positions in cm in the detector frame (x, y as
/// Geometry::X/Y, z along the beam with gap k at z = k · pitch).
struct TruthSegment {
  int64_t run = 0;
  uint64_t event = 0;
  int32_t segment = 0;
  /// PDG code: ±211 charged pions, 2212 protons, 13/−13 muons; 22 for a photon (π0)
  /// sub-shower and 11 for an electron shower or a sparse neutron-induced crossing.
  int pdg = 0;
  double energy_gev = 0;  ///< total energy where the segment starts, GeV
  double x0_cm = 0, y0_cm = 0, z0_cm = 0;  ///< start: creation or entry point
  double x1_cm = 0, y1_cm = 0, z1_cm = 0;  ///< end: stop, interaction or exit point
  int first_layer = -1;  ///< lowest gap crossed, 0-based
  int last_layer = -1;   ///< highest gap crossed, 0-based

  bool operator==(const TruthSegment&) const = default;
};

}  // namespace sdhcal
