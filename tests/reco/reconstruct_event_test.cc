// Known-answer tests of the whole chain on hand-made events (issue 4, item 5).
#include "reco/reconstruct_event.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "core/cycle_clock.h"
#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;
using testing::AddHoughLine;
using testing::AddTrack;

constexpr double kDeg = std::numbers::pi / 180;

class ReconstructEventTest : public ::testing::Test {
 protected:
  EventReco Run(const Event& e, const RecoConfig& config = RecoConfig()) {
    ValidateRecoConfig(config, g_);
    EventReco out;
    ReconstructEvent(e, g_, config, &scratch_, &out);
    return out;
  }
  Geometry g_;
  RecoScratch scratch_;
};

TEST_F(ReconstructEventTest, DefaultConfigIsValidAndThePaperRangeIsNot) {
  EXPECT_NO_THROW(ValidateRecoConfig(RecoConfig(), g_));
  RecoConfig paper_range;
  paper_range.hough.rho_min_cm = 0;
  paper_range.hough.rho_max_cm = 150;
  EXPECT_THROW(ValidateRecoConfig(paper_range, g_), std::invalid_argument);
}

TEST_F(ReconstructEventTest, StraightMuonIsOneWholeTrackAtManyBeamPositions) {
  int events = 0;
  for (const double sx : {0.0, 0.03, -0.06}) {
    for (const double sy : {0.0, -0.04}) {
      for (double x0 = 8; x0 < 92; x0 += 7.3) {
        for (double y0 = 9; y0 < 92; y0 += 11.1) {
          Event e;
          AddTrack(g_, &e, x0, y0, sx, sy);
          const double x_end = x0 + sx * g_.Z(47), y_end = y0 + sy * g_.Z(47);
          if (x_end < 1 || x_end > 98 || y_end < 1 || y_end > 98) continue;
          ++events;
          // The paper's recipe takes every cluster; the default finder trims the clusters
          // that AddTrack's fixed-side second pads put more than 0.75 cm off the line.
          const EventReco r = Run(e, RecoConfig::Paper());
          ASSERT_EQ(r.tracks.size(), 1u) << "x0=" << x0 << " y0=" << y0 << " sx=" << sx;
          const EventReco d = Run(e);
          ASSERT_EQ(d.tracks.size(), 1u) << "x0=" << x0 << " y0=" << y0 << " sx=" << sx;
          // (AddTrack's second pads sit on a fixed side, up to a pad off the line: a worst case;
          // simulated 40 GeV muons keep 98.3 % of their hits on the track, 98.5 % with the
          // paper's recipe, docs/RECO.md.)
          EXPECT_GE(d.tracks[0].n_clusters, 30) << "x0=" << x0 << " y0=" << y0 << " sx=" << sx;
          EXPECT_GE(d.tracks[0].last_layer - d.tracks[0].first_layer, 40);
          EXPECT_NEAR(d.tracks[0].fit.x.slope, sx, 0.01);
          EXPECT_NEAR(d.tracks[0].fit.y.slope, sy, 0.01);
          const Track& t = r.tracks[0];
          EXPECT_EQ(t.n_clusters, 48) << "x0=" << x0 << " y0=" << y0 << " sx=" << sx;
          EXPECT_EQ(t.n_hits, static_cast<int>(e.hits.size()));
          EXPECT_EQ(t.first_layer, 0);
          EXPECT_EQ(t.last_layer, 47);
          EXPECT_NEAR(t.fit.x.slope, sx, 0.01);
          EXPECT_NEAR(t.fit.y.slope, sy, 0.01);
          EXPECT_TRUE(t.incoming);
          EXPECT_EQ(r.features.nht, r.features.nhit);
          EXPECT_EQ(r.shower_start, -1);
        }
      }
    }
  }
  EXPECT_GT(events, 300);
}

TEST_F(ReconstructEventTest, BeamParallelMuonIsFoundAtThetaHalfPi) {
  Event e;
  AddTrack(g_, &e, 12.0, 53.0, 0, 0);
  const EventReco r = Run(e);
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_DOUBLE_EQ(r.tracks[0].theta, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(r.tracks[0].theta_p, std::numbers::pi / 2);
  EXPECT_NEAR(r.tracks[0].rho_cm, 12.0, 1.0);
  EXPECT_NEAR(r.tracks[0].rho_p_cm, 53.0, 1.0);
  EXPECT_TRUE(r.tracks[0].quality);
  EXPECT_NEAR(r.tracks[0].length_cm, g_.Z(47), 1.0);
}

TEST_F(ReconstructEventTest, WithoutGrowthTheMuonIsStillOneTrack) {
  RecoConfig literal = RecoConfig::Paper();
  literal.growth.enabled = false;
  Event e;
  AddTrack(g_, &e, 30, 40, 0.05, 0.0);
  const EventReco r = Run(e, literal);
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_GE(r.tracks[0].n_clusters, 20);
  EXPECT_EQ(Run(e, RecoConfig::Paper()).tracks[0].n_clusters, 48);
}

TEST_F(ReconstructEventTest, TwoCrossingTracksGiveTwoTracks) {
  Event e;
  AddTrack(g_, &e, 20, 30, 0.4, 0.3, 0, 47, true, 1);
  AddTrack(g_, &e, 70, 30, -0.4, 0.3, 0, 47, true, 2);
  // The paper's recipe; the default finder splits each line where the other crosses it (a
  // gap with a cluster next to the line) into pieces of the two lines.
  const EventReco r = Run(e, RecoConfig::Paper());
  ASSERT_EQ(r.tracks.size(), 2u);
  std::vector<double> slopes;
  for (int t = 0; t < 2; ++t) {
    EXPECT_GE(r.tracks[t].n_clusters, 40);
    slopes.push_back(r.tracks[t].fit.x.slope);
    // A track's hits come from one line, apart from the pads the two lines share where
    // they cross.
    int from_first = 0, hits = 0;
    for (const int c : r.TrackClusters(t)) {
      const Cluster& cl = r.clusters[c];
      for (int h = cl.hit_begin; h < cl.hit_end; ++h) {
        ++hits;
        from_first += e.hits[r.clusters.hit_index[h]].segment == 1;
      }
    }
    const int majority = std::max(from_first, hits - from_first);
    EXPECT_GE(majority, 0.95 * hits) << "track " << t << " mixes lines";
  }
  std::sort(slopes.begin(), slopes.end());
  EXPECT_NEAR(slopes[0], -0.4, 0.02);
  EXPECT_NEAR(slopes[1], 0.4, 0.02);
}

TEST_F(ReconstructEventTest, AlignmentInZxOnlyIsRejectedBySecondTransform) {
  const int y[12] = {10, 70, 30, 85, 5, 55, 40, 90, 20, 65, 48, 78};
  Event accidental, aligned;
  for (int k = 0; k < 12; ++k) {
    AddHit(g_, &accidental, 30, y[k], 10 + k);
    AddHit(g_, &aligned, 30, 45, 10 + k);
  }
  EXPECT_TRUE(Run(accidental).tracks.empty());
  EXPECT_EQ(Run(aligned).tracks.size(), 1u);
}

TEST_F(ReconstructEventTest, DenseCoreProducesNoTrack) {
  // A shower-like core: pads fired with 50 % probability inside a disc whose radius grows
  // and shrinks with depth (no sharp edges that line up from layer to layer).
  Event e;
  uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  for (int k = 5; k < 40; ++k) {
    const double r = 4 + 8 * std::sin(std::numbers::pi * (k - 5) / 35.0);
    for (int j = 30; j < 66; ++j) {
      for (int i = 30; i < 66; ++i) {
        const double d = std::hypot(i - 47.5, j - 47.5);
        if (d < r && next() % 100 < 50) AddHit(g_, &e, i, j, k, 1 + next() % 3);
      }
    }
  }
  // And a lattice of single pads two apart: every cluster is small, none is isolated.
  for (int k = 5; k < 40; ++k) {
    for (int j = 10; j < 30; j += 2) {
      for (int i = 70; i < 90; i += 2) AddHit(g_, &e, i, j, k);
    }
  }
  const EventReco r = Run(e);
  EXPECT_GT(r.clusters.size(), 3500);
  EXPECT_TRUE(r.tracks.empty());
  EXPECT_EQ(r.features.nht, 0);
}

TEST_F(ReconstructEventTest, LinesAtAllAnglesAndBothRhoSignsAreFound) {
  // Lines z cos θ + x sin θ = ρ from θ = 10.8° to 169.2°. A peak needs 7 votes in ONE bin
  // (paper §2.2), and away from a θ sample the votes of a line drift by up to ~1.5 cm in ρ,
  // so short lines can split over two bins: lines off a θ sample are required here when
  // they have ≥ 13 clusters, lines on a θ sample (10.8°, 18°, 90°, 162°, 169.2°, with ρ at a
  // bin centre) from 7 clusters. At exactly 10° a line crosses at most 7 layers and is not
  // found (docs/RECO.md gives the measured rates for short lines).
  int lines = 0, negative_rho = 0, positive_rho_obtuse = 0, short_lines = 0;
  std::vector<double> angles = {10.8, 18.0};
  for (int deg = 20; deg <= 160; deg += 10) angles.push_back(deg);
  for (const double deg : {162.0, 169.2}) angles.push_back(deg);
  for (const double deg : angles) {
    const bool on_sample = std::abs(deg / 1.8 - std::round(deg / 1.8)) < 1e-9;
    const double theta = deg * kDeg;
    for (double rho = -129.5; rho <= 160; rho += 3) {
      Event e;
      AddHoughLine(g_, &e, theta, rho, 50.3);
      const int n = static_cast<int>(e.hits.size());
      if (n < (on_sample ? 7 : 13)) continue;
      ++lines;
      short_lines += n < 13;
      negative_rho += rho < 0;
      positive_rho_obtuse += rho > 0 && deg > 90;
      const EventReco r = Run(e, RecoConfig::Paper());  // the Hough transform's reach
      ASSERT_EQ(r.tracks.size(), 1u) << "theta=" << deg << " rho=" << rho << " n=" << n;
      const Track& t = r.tracks[0];
      EXPECT_EQ(t.n_clusters, n) << deg << " " << rho;
      // The peak θ lies within two samples (3.6°); the fit gives the precise direction.
      EXPECT_NEAR(t.theta, theta, 3.7 * kDeg) << deg << " " << rho;
      if (on_sample && n >= 13) {
        EXPECT_NEAR(t.rho_cm, rho, 1.0) << deg << " " << rho;
      }
      // Direction of the line in (z, x) is (−sin θ, cos θ): dx/dz = −cot θ.
      const double true_angle = std::atan(-1 / std::tan(theta));
      EXPECT_NEAR(std::atan(t.fit.x.slope), true_angle, 1.0 * kDeg) << deg << " " << rho;
    }
  }
  EXPECT_GT(lines, 500);
  EXPECT_GT(short_lines, 50);
  EXPECT_GT(negative_rho, 100);
  EXPECT_GT(positive_rho_obtuse, 100);
}

TEST_F(ReconstructEventTest, LinesWithinOneLayerAreNeverTracks) {
  Event along_x, diagonal, two_layers;
  for (int n = 0; n < 30; ++n) AddHit(g_, &along_x, 3 * n + 1, 40, 20);
  for (int n = 0; n < 30; ++n) AddHit(g_, &diagonal, 3 * n + 1, 3 * n + 2, 33);
  for (int n = 0; n < 16; ++n) {
    AddHit(g_, &two_layers, 6 * n + 1, 40, 11);
    AddHit(g_, &two_layers, 6 * n + 4, 40, 12);
  }
  EXPECT_TRUE(Run(along_x).tracks.empty());
  EXPECT_TRUE(Run(diagonal).tracks.empty());
  EXPECT_TRUE(Run(two_layers).tracks.empty());
}

TEST_F(ReconstructEventTest, ReusedBuffersGiveIdenticalResults) {
  Event a, b;
  AddTrack(g_, &a, 20, 30, 0.4, 0.3);
  AddTrack(g_, &a, 70, 30, -0.4, 0.3);
  AddTrack(g_, &b, 50, 50, 0, 0);
  RecoScratch fresh;
  EventReco first, again;
  ReconstructEvent(a, g_, RecoConfig(), &fresh, &first);
  EventReco reused;
  ReconstructEvent(b, g_, RecoConfig(), &scratch_, &reused);
  ReconstructEvent(a, g_, RecoConfig(), &scratch_, &reused);
  ASSERT_EQ(first.tracks.size(), reused.tracks.size());
  EXPECT_EQ(first.track_clusters, reused.track_clusters);
  for (size_t t = 0; t < first.tracks.size(); ++t) {
    EXPECT_EQ(first.tracks[t].fit.x.chi2, reused.tracks[t].fit.x.chi2);
  }
}

TEST_F(ReconstructEventTest, StageTimesChargeEveryStageAndChangeNothing) {
  Event e;
  AddTrack(g_, &e, 20, 30, 0.4, 0.3);
  AddTrack(g_, &e, 70, 30, -0.4, 0.3);
  const EventReco plain = Run(e);
  ASSERT_GE(plain.tracks.size(), 2u);  // the default finder splits them where they cross
  RecoStageTimes times;
  EventReco timed;
  for (int k = 0; k < 3; ++k) {
    ReconstructEvent(e, g_, RecoConfig(), &scratch_, &timed, nullptr, &times);
    EXPECT_EQ(timed.track_clusters, plain.track_clusters);
    ASSERT_EQ(timed.tracks.size(), plain.tracks.size());
    for (size_t t = 0; t < plain.tracks.size(); ++t) {
      EXPECT_EQ(timed.tracks[t].fit.x.chi2, plain.tracks[t].fit.x.chi2);
    }
  }
  EXPECT_EQ(times.events, 3);
  // This event passes through every stage (two tracks found, grown and accepted).
  for (int stage = 0; stage < RecoStageTimes::kStages; ++stage) {
    EXPECT_GT(times.ticks[stage], 0u) << RecoStageTimes::Name(stage);
    EXPECT_GT(times.MicrosecondsPerEvent(stage), 0) << RecoStageTimes::Name(stage);
  }
  EXPECT_STREQ(RecoStageTimes::Name(RecoStageTimes::kClustering), "clustering");
  EXPECT_STREQ(RecoStageTimes::Name(RecoStageTimes::kFeatures), "features");
  EXPECT_STREQ(RecoStageTimes::Name(RecoStageTimes::kStages), "?");
  EXPECT_EQ(RecoStageTimes().MicrosecondsPerEvent(0), 0);
}

TEST(CycleClock, TicksConvertToSecondsOfTheSteadyClock) {
  // Only lower bounds on the sleep (a busy machine may oversleep, never undersleep).
  const uint64_t c0 = CycleClockNow();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const uint64_t c1 = CycleClockNow();
  const double steady =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double seconds = static_cast<double>(c1 - c0) / CycleClockTicksPerSecond();
  EXPECT_GE(seconds, 0.029);
  // The two clocks agree: the calibration is over 20 ms, and a wrong rate would be off by far
  // more than 2 %; the 1 ms allows for a preemption between the paired reads on a busy machine.
  EXPECT_NEAR(seconds, steady, 0.02 * steady + 1e-3);
}

TEST_F(ReconstructEventTest, EmptyEvent) {
  const EventReco r = Run(Event());
  EXPECT_TRUE(r.tracks.empty());
  EXPECT_EQ(r.features.nhit, 0);
  EXPECT_EQ(r.shower_start, -1);
}

}  // namespace
}  // namespace sdhcal
