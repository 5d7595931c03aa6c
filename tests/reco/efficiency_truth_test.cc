// Truth validation of the efficiency estimator (issue 6): layers simulated at 0.80, 0.90 and
// 0.70 and a dead ASIC come back from HT tracks, in muon runs and inside pion showers.
#include <gtest/gtest.h>

#include <cmath>

#include "reco/layer_efficiency.h"
#include "sim/simulator.h"

namespace sdhcal {
namespace {

constexpr int kDeadLayer = 15, kDeadAsic = 78;  // ASIC (6, 6): the beam spot crosses it

EfficiencyMap Measure(const std::string& particle, int events, uint64_t seed,
                      double gain_loss = SimConfig{}.digitizer.beam_gain_loss) {
  const Geometry g;
  SimConfig sim;
  sim.digitizer.beam_gain_loss = gain_loss;
  sim.beam.particle = particle;
  sim.beam.energy_gev = 40;
  sim.seed = seed;
  sim.digitizer.layer_efficiency = {{10, 0.80}, {20, 0.90}, {30, 0.70}};
  sim.digitizer.dead_asics = {{kDeadLayer, kDeadAsic}};
  const Simulator simulator(sim, g);
  EfficiencyConfig config;
  config.dead_asics = {{kDeadLayer, kDeadAsic}};
  EfficiencyMap map(g, config);
  // The estimator sees the dead ASIC through the config; a second map without it must read 0.
  const RecoConfig reco_config;
  RecoScratch scratch;
  EventReco reco;
  SimEvent ev;
  std::vector<int> ids;
  for (int n = 0; n < events; ++n) {
    simulator.Generate(n, &ev);
    ReconstructEvent(ev.event, g, reco_config, &scratch, &reco);
    map.AddEvent(reco, &ids);
  }
  return map;
}

// |measured − true| within `systematic` plus 3 statistical standard deviations.
void ExpectLayer(const EfficiencyMap& map, int k, double truth, double systematic) {
  const EfficiencyCell& c = map.layer(k);
  ASSERT_GT(c.tracks, 100) << "layer " << k;
  const double sigma = std::sqrt(truth * (1 - truth) / c.tracks);
  EXPECT_NEAR(c.Efficiency(), truth, systematic + 3 * sigma)
      << "layer " << k << " (" << c.tracks << " crossings)";
}

TEST(EfficiencyTruthTest, MuonRunsGiveBackTheSimulatedEfficiencies) {
  const EfficiencyMap map = Measure("mu-", 1500, 7);
  ExpectLayer(map, 10, 0.80, 0.01);
  ExpectLayer(map, 20, 0.90, 0.01);
  ExpectLayer(map, 30, 0.70, 0.01);
  for (int k : {3, 8, 25, 40, 44}) ExpectLayer(map, k, 0.96, 0.01);
  EXPECT_EQ(map.asic(kDeadLayer, kDeadAsic).tracks, 0);
  EXPECT_GT(map.vetoed_dead(), 0);
  // The efficiencies above hold under the beam's gain loss (the default); the single-MIP
  // multiplicity there is below the digitiser's nominal one, which a run without the loss
  // gives back at normal incidence.
  const double nominal = SimConfig{}.digitizer.mip_multiplicity;
  EXPECT_LT(map.layer(25).Multiplicity(), nominal - 0.1);
  EXPECT_NEAR(Measure("mu-", 1500, 7, 0.0).layer(25).Multiplicity(), nominal, 0.1);
}

TEST(EfficiencyTruthTest, ShowerTracksGiveBackTheSimulatedEfficiencies) {
  const EfficiencyMap map = Measure("pi-", 1200, 8);
  // Shower tracks: within ±2 % absolute (the tolerance) plus statistics.
  ExpectLayer(map, 10, 0.80, 0.02);
  ExpectLayer(map, 20, 0.90, 0.02);
  ExpectLayer(map, 30, 0.70, 0.02);
  for (int k : {5, 25, 35}) ExpectLayer(map, k, 0.96, 0.01);
}

TEST(EfficiencyTruthTest, DeadAsicReadsZeroWhenNotExcluded) {
  const Geometry g;
  SimConfig sim;
  sim.beam.particle = "mu-";
  sim.beam.energy_gev = 40;
  sim.seed = 9;
  sim.beam.x_cm = sim.beam.y_cm = 54.1;  // the centre of ASIC (6, 6)
  sim.digitizer.dead_asics = {{kDeadLayer, kDeadAsic}};
  const Simulator simulator(sim, g);
  EfficiencyMap map(g, {});
  RecoScratch scratch;
  EventReco reco;
  SimEvent ev;
  std::vector<int> ids;
  for (int n = 0; n < 1500; ++n) {
    simulator.Generate(n, &ev);
    ReconstructEvent(ev.event, g, RecoConfig(), &scratch, &reco);
    map.AddEvent(reco, &ids);
  }
  const EfficiencyCell& dead = map.asic(kDeadLayer, kDeadAsic);
  ASSERT_GT(dead.tracks, 30);
  EXPECT_EQ(dead.efficient, 0) << dead.efficient << " of " << dead.tracks;
  EXPECT_GT(map.asic(kDeadLayer + 1, kDeadAsic).Efficiency(), 0.9);
}

}  // namespace
}  // namespace sdhcal
