// Stage 1's first step (clustering.h): checks an event's hits against the geometry and lists
// them in (k, j, i) order, without sorting when they already are (as the simulation and the
// readers write them), so that the reconstruction depends on the set of hits only.
#pragma once

#include <vector>

#include "core/event.h"
#include "core/geometry.h"

namespace sdhcal {

/// Caller-owned buffers of OrderHitsByLayer, reused across events.
struct HitsByLayer {
  std::vector<int> order;     ///< hit indices sorted by (k, j, i), when the input is not
  std::vector<int> identity;  ///< 0, 1, 2, …: the order of hits already sorted by layer
  std::vector<int> start;     ///< layer k's hits: [start[k], start[k + 1]) of the order
  const int* ordered = nullptr;  ///< what the last OrderHitsByLayer returned
};

/// Returns the hit indices of `event` layer by layer, in (j, i) order within a layer (ties, a
/// pad listed twice, in input order; layer k from index s->start[k] to s->start[k + 1],
/// k = 0 … n_layers − 1): s->identity.data() when the hits are already in that order, else
/// s->order.data(). Throws std::invalid_argument,
/// naming the event and the hit, for the first hit outside `geometry`.
const int* OrderHitsByLayer(const Event& event, const Geometry& geometry, HitsByLayer* s);

}  // namespace sdhcal
