// HitObservables and the comparison statistics on hand-built events with known answers.
#include "analysis/hit_observables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/sample_rng.h"

namespace sdhcal::report {
namespace {

Hit H(int i, int j, int k, int threshold) {
  Hit h;
  h.i = static_cast<uint8_t>(i);
  h.j = static_cast<uint8_t>(j);
  h.k = static_cast<uint8_t>(k);
  h.threshold = static_cast<uint8_t>(threshold);
  return h;
}

// Four hits on the corners of a 2 × 2-pad square around pad (11, 11), in layers 0 and 2.
Event SquareEvent() {
  Event e;
  e.event = 1;
  e.hits = {H(10, 10, 0, 1), H(12, 10, 0, 2), H(10, 12, 2, 3), H(12, 12, 2, 1)};
  return e;
}

TEST(HitObservablesTest, KnownEvent) {
  const Geometry g;
  HitObservables obs(g);
  obs.Add(SquareEvent());
  EXPECT_EQ(obs.events(), 1);
  EXPECT_EQ(obs.hits(), 4);
  EXPECT_DOUBLE_EQ(obs.MeanNhit().value, 4);
  EXPECT_DOUBLE_EQ(obs.ThresholdFraction(1).value, 0.5);
  EXPECT_DOUBLE_EQ(obs.ThresholdFraction(2).value, 0.25);
  EXPECT_DOUBLE_EQ(obs.ThresholdFraction(3).value, 0.25);
  EXPECT_DOUBLE_EQ(obs.MeanFiredLayers().value, 2);
  EXPECT_DOUBLE_EQ(obs.MeanHitLayer().value, 1);
  EXPECT_DOUBLE_EQ(obs.MeanEventMeanLayer().value, 1);
  EXPECT_DOUBLE_EQ(obs.MeanHitsPerFiredLayer().value, 2);
  // Barycentre at the centre of pad (11, 11): every hit is √2 pitches away.
  const double r = std::sqrt(2.0) * g.pad_pitch_cm;
  EXPECT_NEAR(obs.MeanHitRadius().value, r, 1e-12);
  const std::vector<Measured> radial = obs.RadialProfile();
  ASSERT_EQ(radial.size(), 39u);  // ⌈40 cm / 1.0408 cm⌉ bins of one pitch
  EXPECT_DOUBLE_EQ(radial[1].value, 4);  // r = 1.47 cm is in [1.04, 2.08)
  EXPECT_DOUBLE_EQ(radial[0].value, 0);
  EXPECT_EQ(obs.radial_overflow(), 0);
  const std::vector<Measured> profile = obs.LayerProfile();
  ASSERT_EQ(profile.size(), 48u);
  EXPECT_DOUBLE_EQ(profile[0].value, 2);
  EXPECT_DOUBLE_EQ(profile[1].value, 0);
  EXPECT_DOUBLE_EQ(profile[2].value, 2);
  EXPECT_DOUBLE_EQ(obs.ThresholdFractionByLayer(2)[0].value, 0.5);
  EXPECT_DOUBLE_EQ(obs.ThresholdFractionByLayer(3)[2].value, 0.5);
  EXPECT_TRUE(std::isnan(obs.ThresholdFractionByLayer(2)[1].value));  // no hits in layer 1
  EXPECT_EQ(obs.Histogram(HitObservable::kFiredLayers).counts[2], 1);
  EXPECT_EQ(obs.Histogram(HitObservable::kNhit).counts[0], 1);  // bin [0, 10)
}

TEST(HitObservablesTest, EmptyEventCountsWithNhitZero) {
  HitObservables obs{Geometry{}};
  obs.Add(SquareEvent());
  obs.Add(Event{});
  EXPECT_EQ(obs.events(), 2);
  EXPECT_DOUBLE_EQ(obs.MeanNhit().value, 2);
  EXPECT_DOUBLE_EQ(obs.MeanFiredLayers().value, 1);
  EXPECT_EQ(obs.Histogram(HitObservable::kEventMeanLayer).entries, 1);  // not the empty one
  EXPECT_DOUBLE_EQ(obs.LayerProfile()[0].value, 1);                     // per event
  EXPECT_DOUBLE_EQ(obs.RmsNhit(), std::sqrt(8.0));                      // (4, 0): σ = √8
}

TEST(HitObservablesTest, HitOutsideTheGeometryThrows) {
  HitObservables obs{Geometry{}};
  Event e;
  e.hits = {H(96, 0, 0, 1)};
  EXPECT_THROW(obs.Add(e), std::out_of_range);
  e.hits = {H(0, 0, 0, 4)};
  EXPECT_THROW(obs.Add(e), std::out_of_range);
}

TEST(HitObservablesTest, BadConfigIsRejected) {
  HitObservablesConfig c;
  c.nhit_bin = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = {};
  c.radial_max_cm = -1;
  EXPECT_THROW(HitObservables(Geometry{}, c), std::invalid_argument);
}

// Poisson(mean) hits per event at random pads, thresholds 80/15/5 %.
HitObservables PoissonSample(double mean, uint64_t seed, int events) {
  HitObservables obs{Geometry{}};
  sdhcal::testing::SampleRng rng(seed);
  for (int n = 0; n < events; ++n) {
    int count = 0;
    for (double p = rng.Uniform(); p > std::exp(-mean); p *= rng.Uniform()) ++count;
    Event e;
    e.event = static_cast<uint64_t>(n);
    for (int h = 0; h < count; ++h) {
      const double u = rng.Uniform();
      e.hits.push_back(H(40 + static_cast<int>(rng.Below(16)), 40 + static_cast<int>(rng.Below(16)),
                         static_cast<int>(rng.Below(30)), u < 0.8 ? 1 : u < 0.95 ? 2 : 3));
    }
    obs.Add(e);
  }
  return obs;
}

constexpr HitObservable kAll[] = {
    HitObservable::kNhit,           HitObservable::kThresholds,
    HitObservable::kLayerProfile,   HitObservable::kFiredLayers,
    HitObservable::kEventMeanLayer, HitObservable::kRadial,
    HitObservable::kHitsPerFiredLayer, HitObservable::kThreshold2VsLayer,
    HitObservable::kThreshold3VsLayer};

TEST(HitObservablesTest, IdenticalSamplesGiveZeroChi2AndKs) {
  const HitObservables a = PoissonSample(50, 3, 400);
  const HitObservables b = PoissonSample(50, 3, 400);
  for (HitObservable o : kAll) {
    const HitObservableComparison c = CompareHitObservable(a, b, o);
    EXPECT_EQ(c.chi2.chi2, 0) << HitObservableName(o);
    EXPECT_GT(c.chi2.ndf, 0) << HitObservableName(o);
    if (o != HitObservable::kThreshold2VsLayer && o != HitObservable::kThreshold3VsLayer) {
      EXPECT_EQ(c.ks, 0) << HitObservableName(o);
    }
  }
}

TEST(HitObservablesTest, DifferentPoissonMeansGiveALargeChi2) {
  const HitObservables ref = PoissonSample(50, 3, 2000);
  const HitObservables same = PoissonSample(50, 4, 2000);
  const HitObservables other = PoissonSample(65, 5, 2000);
  const HitObservableComparison c_same = CompareHitObservable(same, ref, HitObservable::kNhit);
  const HitObservableComparison c_other = CompareHitObservable(other, ref, HitObservable::kNhit);
  EXPECT_LT(c_same.chi2.PerNdf(), 2.0);
  EXPECT_LT(c_same.ks, 0.06);
  EXPECT_GT(c_other.chi2.PerNdf(), 20.0);
  EXPECT_GT(c_other.ks, 0.5);
  // The threshold mix is the same in both: no significant difference.
  EXPECT_LT(CompareHitObservable(other, ref, HitObservable::kThresholds).chi2.PerNdf(), 5.0);
}

TEST(HitObservablesTest, MergeEqualsOneStream) {
  const Geometry g;
  HitObservables all(g), first(g), second(g);
  sdhcal::testing::SampleRng rng(1);
  for (int n = 0; n < 50; ++n) {
    Event e = SquareEvent();
    e.hits.erase(e.hits.begin() + static_cast<long>(1 + rng.Below(4)), e.hits.end());
    all.Add(e);
    (n < 20 ? first : second).Add(e);
  }
  first.Merge(second);
  EXPECT_EQ(first.events(), all.events());
  EXPECT_EQ(first.hits(), all.hits());
  EXPECT_NEAR(first.MeanNhit().value, all.MeanNhit().value, 1e-12);
  EXPECT_NEAR(first.RmsNhit(), all.RmsNhit(), 1e-12);
  for (HitObservable o : kAll) {
    EXPECT_EQ(CompareHitObservable(first, all, o).chi2.chi2, 0) << HitObservableName(o);
  }
  HitObservablesConfig other_binning;
  other_binning.nhit_bin = 5;
  EXPECT_THROW(first.Merge(HitObservables(g, other_binning)), std::invalid_argument);
}

TEST(CompareStatsTest, ShapeChi2AndKolmogorovKnownValues) {
  BinnedCounts a(0, 2, 2), r(0, 2, 2);
  a.counts = {10, 0};
  a.entries = 10;
  r.counts = {5, 5};
  r.entries = 10;
  // bin 0: (1 − 0.5)² / (10/100 + 5/100); bin 1: 0.5² / (5/100).
  const Chi2 c = ShapeChi2(a, r);
  EXPECT_NEAR(c.chi2, 0.25 / 0.15 + 5.0, 1e-12);
  EXPECT_EQ(c.ndf, 1);
  EXPECT_DOUBLE_EQ(KolmogorovDistance(a, r), 0.5);
  // Shapes, not totals: twice the counts is the same shape.
  BinnedCounts twice = r;
  twice.counts = {10, 10};
  twice.entries = 20;
  EXPECT_EQ(ShapeChi2(twice, r).chi2, 0);
  EXPECT_TRUE(std::isnan(ShapeChi2(BinnedCounts(0, 2, 2), r).chi2));
  EXPECT_THROW(ShapeChi2(BinnedCounts(0, 3, 2), r), std::invalid_argument);
  const Measured p[] = {{1, 0.1}, {kNaN, kNaN}}, q[] = {{1.2, 0.1}, {1, 1}};
  const Chi2 pc = PointsChi2(p, q);
  EXPECT_NEAR(pc.chi2, 0.04 / 0.02, 1e-12);
  EXPECT_EQ(pc.ndf, 1);
}

TEST(HitObservablesTest, SummaryRowsAndRatios) {
  std::vector<HitSample> samples;
  samples.push_back({"ref", "a.csv", PoissonSample(50, 3, 300)});
  samples.push_back({"sim", "b.csv", PoissonSample(50, 3, 300)});
  const std::vector<HitSummaryRow> rows = HitSummary(samples);
  ASSERT_EQ(rows.size(), 32u);
  EXPECT_EQ(rows[3].observable, "mean_nhit");
  EXPECT_TRUE(std::isnan(rows[3].ratio.value));  // the reference
  EXPECT_DOUBLE_EQ(rows[16 + 3].ratio.value, 1.0);
  EXPECT_EQ(rows[16 + 3].chi2.chi2, 0);
  EXPECT_EQ(rows[16 + 3].ks, 0);
  EXPECT_EQ(rows[16 + 2].observable, "dropped_out_of_geometry");
  EXPECT_EQ(rows[16 + 2].value.value, 0);
}

}  // namespace
}  // namespace sdhcal::report
