// Hand-made events with known answers for the reconstruction tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"

namespace sdhcal::testing {

/// Adds a hit if the pad exists and is not yet fired.
inline void AddHit(const Geometry& g, Event* e, long i, long j, long k, int threshold = 1,
                   int segment = -1) {
  if (!g.Contains(i, j, k)) return;
  for (const Hit& h : e->hits) {
    if (h.i == i && h.j == j && h.k == k) return;
  }
  e->hits.push_back(Hit{static_cast<uint8_t>(i), static_cast<uint8_t>(j), static_cast<uint8_t>(k),
                        static_cast<uint8_t>(threshold), segment});
}

/// A straight particle x = x0 + sx·z, y = y0 + sy·z (cm) through layers [k0, k1]: per layer
/// the crossed pad, plus one neighbour pad in two layers out of three (pad multiplicity
/// about 1.7, as for a MIP). Layers where the line leaves the detector get no hit.
inline void AddTrack(const Geometry& g, Event* e, double x0, double y0, double sx, double sy,
                     int k0 = 0, int k1 = -1, bool multiplicity = true, int segment = -1) {
  if (k1 < 0) k1 = g.n_layers - 1;
  for (int k = k0; k <= k1; ++k) {
    const double z = g.Z(k), x = x0 + sx * z, y = y0 + sy * z;
    if (x < 0 || y < 0) continue;
    const long i = static_cast<long>(std::floor(x / g.pad_pitch_cm));
    const long j = static_cast<long>(std::floor(y / g.pad_pitch_cm));
    AddHit(g, e, i, j, k, 1, segment);
    if (!multiplicity) continue;
    if (k % 3 == 1) AddHit(g, e, i + 1, j, k, 1, segment);
    if (k % 3 == 2) AddHit(g, e, i, j + 1, k, 2, segment);
  }
}

/// A line in the (z, x) plane given by its Hough parameters: the points with
/// z cos θ + x sin θ = ρ, at a fixed y, one single-pad hit per layer it crosses.
inline void AddHoughLine(const Geometry& g, Event* e, double theta, double rho, double y) {
  for (int k = 0; k < g.n_layers; ++k) {
    const double z = g.Z(k);
    const double x = (rho - z * std::cos(theta)) / std::sin(theta);
    if (x < 0 || x >= g.WidthX()) continue;
    AddHit(g, e, static_cast<long>(std::floor(x / g.pad_pitch_cm)),
           static_cast<long>(std::floor(y / g.pad_pitch_cm)), k);
  }
}

}  // namespace sdhcal::testing
