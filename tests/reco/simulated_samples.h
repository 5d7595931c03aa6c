// Simulated showers for the reconstruction's oracle tests: events of a few beam samples from
// the fast simulation, handed one by one to the test.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>

#include "core/geometry.h"
#include "sim/simulator.h"

namespace sdhcal::testing {

/// One beam sample: particle name and energy (GeV).
struct BeamSample {
  const char* particle;
  double energy_gev;
};

/// Calls f(event, label) for events 0 … n − 1 of each sample in turn (simulation seed `seed`),
/// stopping at the first fatal failure of the test. Returns how many events f was given
/// without one. label reads "pi- 80 GeV event 3".
template <typename F>
int ForEachSimulatedEvent(const Geometry& g, std::initializer_list<BeamSample> samples,
                          uint64_t seed, int n, F f) {
  int events = 0;
  for (const BeamSample& s : samples) {
    SimConfig config;
    config.beam.particle = s.particle;
    config.beam.energy_gev = s.energy_gev;
    config.seed = seed;
    const Simulator sim(config, g);
    SimEvent ev;
    for (int k = 0; k < n; ++k) {
      sim.Generate(k, &ev);
      f(ev.event, std::string(s.particle) + " " + std::to_string(static_cast<int>(s.energy_gev)) +
                      " GeV event " + std::to_string(k));
      if (::testing::Test::HasFatalFailure()) return events;
      ++events;
    }
  }
  return events;
}

}  // namespace sdhcal::testing
