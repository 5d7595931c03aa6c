#include "analysis/truth_matching.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/evaluation.h"
#include "reco/reco_config.h"
#include "tests/reco/synthetic_events.h"

namespace sdhcal::analysis {
namespace {

TruthSegment Segment(int id, int pdg, double z0, double z1, double x0 = 50, double x1 = 50) {
  TruthSegment s;
  s.segment = id;
  s.pdg = pdg;
  s.x0_cm = x0;
  s.x1_cm = x1;
  s.y0_cm = s.y1_cm = 50;
  s.z0_cm = z0;
  s.z1_cm = z1;
  return s;
}

TEST(EvaluationConfigTest, DefaultsAreTheFlagDefaultsAndValid) {
  const EvaluationConfig c;
  EXPECT_EQ(c.min_layers, 7);
  EXPECT_EQ(c.match_fraction, 0.5);
  EXPECT_EQ(c.kink_deg, 10.0);
  EXPECT_NO_THROW(c.Validate());
}

TEST(EvaluationConfigTest, ValidateNamesTheBadFlag) {
  EvaluationConfig c;
  c.min_layers = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = {};
  c.match_fraction = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = {};
  c.kink_deg = 181;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = {};
  c.length_class_edges = {13, 10};
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = {};
  c.length_class_edges = {7};  // not above min_layers
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

TEST(EvaluationConfigTest, LengthClassesAreTheSevenTenThirteenTwentyBins) {
  const EvaluationConfig c;
  ASSERT_EQ(c.LengthClasses(), 4);
  EXPECT_EQ(c.LengthClass(7), 0);
  EXPECT_EQ(c.LengthClass(9), 0);
  EXPECT_EQ(c.LengthClass(10), 1);
  EXPECT_EQ(c.LengthClass(12), 1);
  EXPECT_EQ(c.LengthClass(13), 2);
  EXPECT_EQ(c.LengthClass(19), 2);
  EXPECT_EQ(c.LengthClass(20), 3);
  EXPECT_EQ(c.LengthClass(48), 3);
  EXPECT_EQ(c.LengthClassName(0), "7-9");
  EXPECT_EQ(c.LengthClassName(1), "10-12");
  EXPECT_EQ(c.LengthClassName(2), "13-19");
  EXPECT_EQ(c.LengthClassName(3), ">=20");
}

TEST(SegmentChainsTest, StraightContinuationsChainAndKinksOrPhotonsDoNot) {
  std::vector<TruthSegment> segs = {Segment(0, -211, 0, 10), Segment(1, 2212, 10, 20),
                                    Segment(2, 2212, 20, 30, 50, 60),  // turns by 45°
                                    Segment(3, 22, 10, 20)};
  const std::vector<int> chain = SegmentChains(segs, 10 * std::numbers::pi / 180);
  EXPECT_EQ(chain[0], chain[1]);
  EXPECT_NE(chain[1], chain[2]);
  EXPECT_NE(chain[0], chain[3]);
  // With a 50° allowance the kinked segment joins.
  const std::vector<int> wide = SegmentChains(segs, 50 * std::numbers::pi / 180);
  EXPECT_EQ(wide[0], wide[2]);
}

// A beam muon through every layer whose hits all carry segment 0.
struct MuonEvent {
  Geometry geometry;
  Event event;
  EventReco reco;
  std::vector<TruthSegment> segments;
  MuonEvent() {
    testing::AddTrack(geometry, &event, 40.3, 55.1, 0.0, 0.0, 0, -1, false, 0);
    RecoScratch scratch;
    ReconstructEvent(event, geometry, RecoConfig{}, &scratch, &reco);
    segments = {Segment(0, 13, -2.6, geometry.Z(geometry.n_layers - 1) + 1, 40.3, 40.3)};
    segments[0].y0_cm = segments[0].y1_cm = 55.1;
  }
};

TEST(MatchEventTruthTest, AMuonIsFindableAndMatchedWithFullPurity) {
  const MuonEvent m;
  ASSERT_EQ(m.reco.tracks.size(), 1u);
  EventTruth t;
  MatchEventTruth(m.event, m.reco, &m.segments, EvaluationConfig{}, &t);
  EXPECT_EQ(t.n_tracks, 1);
  EXPECT_EQ(t.findable, 1);
  EXPECT_EQ(t.findable_matched, 1);
  EXPECT_EQ(t.findable_chain_matched, 1);
  EXPECT_EQ(t.by_length, (std::vector<int>{0, 0, 0, 1}));  // 48 layers: >= 20
  ASSERT_EQ(t.tracks.size(), 1u);
  EXPECT_TRUE(t.tracks[0].matched);
  EXPECT_DOUBLE_EQ(t.tracks[0].purity, 1.0);
  EXPECT_DOUBLE_EQ(t.tracks[0].chain_purity, 1.0);
  EXPECT_NEAR(t.tracks[0].angle_deg, 0.0, 0.5);
}

TEST(MatchEventTruthTest, WithoutTruthEveryTrackIsAFake) {
  const MuonEvent m;
  EventTruth t;
  MatchEventTruth(m.event, m.reco, nullptr, EvaluationConfig{}, &t);
  EXPECT_EQ(t.findable, 0);
  ASSERT_EQ(t.tracks.size(), 1u);
  EXPECT_FALSE(t.tracks[0].matched);
  SampleEvaluation s;
  s.by_length.assign(4, 0);
  s.by_length_matched.assign(4, 0);
  s.Add(t);
  EXPECT_EQ(s.fake_tracks, 1u);
  EXPECT_EQ(s.matched_tracks, 0u);
}

TEST(MatchEventTruthTest, AnElectronSegmentIsNeverFindable) {
  MuonEvent m;
  m.segments[0].pdg = 11;
  EventTruth t;
  MatchEventTruth(m.event, m.reco, &m.segments, EvaluationConfig{}, &t);
  EXPECT_EQ(t.findable, 0);
  EXPECT_FALSE(t.tracks[0].matched);
}

TEST(MatchEventTruthTest, TooFewLayersIsNotFindable) {
  const MuonEvent m;
  EvaluationConfig c;
  c.min_layers = 49;
  c.length_class_edges = {};
  EventTruth t;
  MatchEventTruth(m.event, m.reco, &m.segments, c, &t);
  EXPECT_EQ(t.findable, 0);
  EXPECT_TRUE(t.tracks[0].matched);  // the track still matches its segment
}

TEST(SummariseTest, MeanRmsMedian) {
  const ValueSummary s = Summarise({3, 1, 2, 4});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.rms, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(Summarise({}).n, 0u);
}

}  // namespace
}  // namespace sdhcal::analysis
