// The end-to-end differential test of issue 30: ReconstructEvent at every SIMD level against
// the reference reconstruction (reco/reference/reconstruct_reference.h), features and tracks
// identical to the last bit, on simulated events of every particle and several energies, on
// the Geant4 reference sample and on a raw DAQ run. A level the CPU lacks (or that
// SDHCAL_SIMD=plain hides) is reported SKIPPED, never passed.
#include <gtest/gtest.h>

#include <cstring>
#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "io/hit_io.h"
#include "reco/reconstruct_event.h"
#include "reco/reference/reconstruct_reference.h"
#include "tests/reco/simulated_samples.h"

namespace sdhcal {
namespace {

// Exact equality of doubles, bit for bit (NaN equal to itself).
bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameLine(const LineFit& a, const LineFit& b, const std::string& what) {
  EXPECT_TRUE(Same(a.intercept_cm, b.intercept_cm) && Same(a.slope, b.slope) &&
              Same(a.chi2, b.chi2) && a.ndf == b.ndf && a.ok == b.ok)
      << what;
}

// Features and tracks of `got` and `want` identical; returns false after the first mismatch.
bool ExpectSameReco(const EventReco& got, const EventReco& want, const std::string& label) {
  const EventFeatures &f = got.features, &g = want.features;
  EXPECT_TRUE(f.nhit == g.nhit && f.n1 == g.n1 && f.n2 == g.n2 && f.n3 == g.n3 &&
              f.nht == g.nht && f.nht1 == g.nht1 && f.nht2 == g.nht2 && f.nht3 == g.nht3 &&
              f.ntracks == g.ntracks && f.shower_start == g.shower_start)
      << label << ": features";
  EXPECT_EQ(got.track_clusters, want.track_clusters) << label;
  EXPECT_EQ(got.tracks.size(), want.tracks.size()) << label;
  if (::testing::Test::HasFailure()) return false;
  for (size_t t = 0; t < got.tracks.size(); ++t) {
    const Track &a = got.tracks[t], &b = want.tracks[t];
    const std::string what = label + " track " + std::to_string(t);
    EXPECT_TRUE(a.cluster_begin == b.cluster_begin && a.cluster_end == b.cluster_end &&
                a.n_clusters == b.n_clusters && a.n_hits == b.n_hits &&
                a.first_layer == b.first_layer && a.last_layer == b.last_layer &&
                a.quality == b.quality && a.incoming == b.incoming)
        << what;
    EXPECT_TRUE(Same(a.theta, b.theta) && Same(a.rho_cm, b.rho_cm) && Same(a.theta_p, b.theta_p) &&
                Same(a.rho_p_cm, b.rho_p_cm) && Same(a.length_cm, b.length_cm) &&
                Same(a.length_lambda, b.length_lambda) && Same(a.angle_rad, b.angle_rad))
        << what;
    ExpectSameLine(a.fit.x, b.fit.x, what + " x fit");
    ExpectSameLine(a.fit.y, b.fit.y, what + " y fit");
    EXPECT_EQ(a.fit.n_layers, b.fit.n_layers) << what;
  }
  return !::testing::Test::HasFailure();
}

class ReferenceDiff : public ::testing::TestWithParam<SimdLevel> {
 protected:
  void SetUp() override {
    if (GetParam() > SupportedSimdLevel()) {
      GTEST_SKIP() << SimdLevelName(GetParam())
                   << " is not available here (CPU or SDHCAL_SIMD): not compared";
    }
    level_ = std::make_unique<ScopedSimdLevel>(GetParam());
    ASSERT_EQ(ActiveSimdLevel(), GetParam());
  }

  // Reconstructs `event` both ways (one warm scratch across events, as `reco` does) and
  // compares; counts the tracks seen.
  bool Compare(const Event& event, const Geometry& g, const RecoConfig& config,
               const std::string& label) {
    ReconstructEvent(event, g, config, &scratch_, &fast_);
    reference::ReconstructEvent(event, g, config, &reference_);
    tracks_ += static_cast<int>(reference_.tracks.size());
    return ExpectSameReco(fast_, reference_, label);
  }

  // The first `max_events` events of a file.
  int CompareFile(const std::string& path, const Geometry& g, const RecoConfig& config,
                  const HitReaderOptions& options, int max_events) {
    const std::unique_ptr<HitReader> reader = OpenHitReader(path, g, options);
    Event event;
    int n = 0;
    while (n < max_events && reader->Next(&event)) {
      if (!Compare(event, g, config, path + " event " + std::to_string(event.event))) break;
      ++n;
    }
    return n;
  }

  std::unique_ptr<ScopedSimdLevel> level_;
  RecoScratch scratch_;
  EventReco fast_, reference_;
  int tracks_ = 0;
};

TEST_P(ReferenceDiff, SimulatedBeams) {
  const Geometry g;
  RecoConfig config;
  ValidateRecoConfig(config, g);
  const int events = testing::ForEachSimulatedEvent(
      g, {{"pi-", 10}, {"pi-", 40}, {"pi-", 80}, {"mu-", 40}, {"e-", 30}, {"e-", 80}}, 20261224,
      40, [&](const Event& e, const std::string& label) {
        if (!Compare(e, g, config, label)) FAIL() << "first difference: " << label;
      });
  EXPECT_EQ(events, 6 * 40);
  EXPECT_GT(tracks_, 200);  // the comparison saw tracks, not only empty events
}

// Growth off (the paper's literal algorithm) and trimming on: the other branches of a track.
TEST_P(ReferenceDiff, SimulatedPionsOtherSettings) {
  const Geometry g;
  RecoConfig config;
  config.growth.enabled = false;
  config.trim.max_distance_cm = 1.0;
  config.hough.min_votes = 5;
  ValidateRecoConfig(config, g);
  testing::ForEachSimulatedEvent(g, {{"pi-", 50}}, 7, 30,
                                 [&](const Event& e, const std::string& label) {
                                   if (!Compare(e, g, config, label)) FAIL() << label;
                                 });
  EXPECT_GT(tracks_, 30);
}

// Another binning: 0.8 cm ρ bins (the kernels' non-unit bin path) and 150 θ samples (three mask
// words per label in the (z, y) index, where the AVX-512 table falls back to plain kernels).
TEST_P(ReferenceDiff, SimulatedPionsOtherBinning) {
  const Geometry g;
  RecoConfig config;
  config.hough.rho_bin_cm = 0.8;
  config.hough.n_theta = 150;
  ValidateRecoConfig(config, g);
  testing::ForEachSimulatedEvent(g, {{"pi-", 30}, {"mu-", 10}}, 11, 25,
                                 [&](const Event& e, const std::string& label) {
                                   if (!Compare(e, g, config, label)) FAIL() << label;
                                 });
  EXPECT_GT(tracks_, 30);
}

TEST_P(ReferenceDiff, Geant4ReferenceSample) {
  const Geometry g;
  RecoConfig config;
  ValidateRecoConfig(config, g);
  const std::string path = std::string(SDHCAL_SHARED_DATA) + "/reference-sim/pim10evt1000.slcio";
  HitReaderOptions options;  // docs/SIMULATION.md: its collection, 7 hits off the pads dropped
  options.lcio_collection = "HCALEndcap";
  options.out_of_geometry = OutOfGeometry::kDrop;
  EXPECT_EQ(CompareFile(path, g, config, options, 1000), 1000);
}

TEST_P(ReferenceDiff, RawDaqRun) {
  // docs/RAW_DAQ.md, "Real events through reco and display": 55 layers (from its table), a ρ
  // axis to 180 cm, the default Trivent builder (1461 events).
  Geometry g;
  g.n_layers = 55;
  RecoConfig config;
  config.hough.rho_max_cm = 180;
  ValidateRecoConfig(config, g);
  HitReaderOptions options;
  const std::string raw = std::string(SDHCAL_SHARED_DATA) + "/raw-daq/";
  options.raw.geometry = raw + "dif_geometry_2014-12.csv";
  EXPECT_EQ(CompareFile(raw + "SPS_Dec2014_DHCAL_726353_I0_0_1event.slcio", g, config, options,
                        2000),
            1461);
  EXPECT_GE(tracks_, 6);
}

// The reconstruction depends on the set of an event's hits, not on the order a file lists
// them in (reco/hits_by_layer.h): shuffled hits give the same features and tracks to the last
// bit, at the active level and in the reference.
TEST(HitOrder, ShuffledHitsGiveTheSameReconstruction) {
  const Geometry g;
  RecoConfig config;
  ValidateRecoConfig(config, g);
  RecoScratch scratch;
  EventReco sorted, shuffled, reference_shuffled;
  std::mt19937_64 rng(35);
  int tracks = 0;
  const int events = testing::ForEachSimulatedEvent(
      g, {{"pi-", 10}, {"pi-", 80}, {"e-", 30}, {"mu-", 40}}, 35, 60,
      [&](const Event& event, const std::string& label) {
        Event copy = event;
        std::shuffle(copy.hits.begin(), copy.hits.end(), rng);
        ReconstructEvent(event, g, config, &scratch, &sorted);
        ReconstructEvent(copy, g, config, &scratch, &shuffled);
        reference::ReconstructEvent(copy, g, config, &reference_shuffled);
        tracks += static_cast<int>(sorted.tracks.size());
        ASSERT_TRUE(ExpectSameReco(shuffled, sorted, label + " shuffled"));
        ASSERT_TRUE(ExpectSameReco(reference_shuffled, sorted, label + " shuffled, reference"));
      });
  EXPECT_EQ(events, 240);
  EXPECT_GT(tracks, 300);
}

INSTANTIATE_TEST_SUITE_P(Levels, ReferenceDiff,
                         ::testing::Values(SimdLevel::kPlain, SimdLevel::kSse2, SimdLevel::kAvx512),
                         [](const ::testing::TestParamInfo<SimdLevel>& info) {
                           return std::string(SimdLevelName(info.param));
                         });

}  // namespace
}  // namespace sdhcal
