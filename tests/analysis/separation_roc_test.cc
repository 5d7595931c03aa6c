// The e/π ROC (analysis/separation_roc.h) on hand-made samples whose points are known: the
// values of the variables, the selections' rejections and efficiencies with their Wilson
// bounds, the best-point choice and its ties, and a choice made on one sample measured on
// another.
#include "analysis/separation_roc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdhcal::report {
namespace {

EventFeatures Row(const std::string& particle, int ntracks, int shower_start, int n3,
                  int nhit = 100) {
  EventFeatures f;
  f.particle = particle;
  f.energy_gev = 10;
  f.nhit = nhit;
  f.n3 = n3;
  f.ntracks = ntracks;
  f.shower_start = shower_start;
  return f;
}

void Add(std::vector<EventFeatures>* v, int n, const EventFeatures& f) {
  for (int i = 0; i < n; ++i) v->push_back(f);
}

// 100 e−: 97 plain EM showers, 2 with a (fake) track, 1 starting late (layer 4).
// 100 π−: 80 with a track, 10 trackless starting in layer 6, 6 trackless early but sparse
// (n3/nhit = 0.03), 4 trackless, dense, starting in layer 6.
std::vector<EventFeatures> Sample(bool spoil_late_pions = false) {
  std::vector<EventFeatures> v;
  Add(&v, 97, Row("e-", 0, 0, 8));
  Add(&v, 2, Row("e-", 1, 0, 8));
  Add(&v, 1, Row("e-", 0, 4, 8));
  Add(&v, 80, Row("pi-", 1, 10, 3));
  // The measured sample of the tuning test: these 10 fail every condition.
  Add(&v, 10, spoil_late_pions ? Row("pi-", 0, 0, 9) : Row("pi-", 0, 6, 3));
  Add(&v, 6, Row("pi-", 0, 0, 3));
  Add(&v, 4, Row("pi-", 0, 6, 9));
  return v;
}

const RocPoint& Find(const RocEnergy& e, const std::string& description) {
  for (const RocPoint& p : e.points) {
    if (p.selection.Describe() == description) return p;
  }
  throw std::runtime_error("no point " + description);
}

TEST(SeparationRoc, VariablesAndConditions) {
  EXPECT_EQ(RocVariableValue(RocVariable::kShowerStart, Row("pi-", 0, 7, 0)), 7);
  // No shower start: as deep as it gets (one past the 48 layers).
  EXPECT_EQ(RocVariableValue(RocVariable::kShowerStart, Row("pi-", 0, -1, 0)), 48);
  EXPECT_DOUBLE_EQ(RocVariableValue(RocVariable::kThreshold3Fraction, Row("e-", 0, 0, 25)),
                   0.25);
  EXPECT_EQ(RocVariableValue(RocVariable::kThreshold3Fraction, Row("e-", 0, 0, 0, 0)), 0);
  RocSelection s;
  s.min_tracks = 2;
  s.conditions = {{RocVariable::kShowerStart, 5}, {RocVariable::kThreshold3Fraction, 0.04}};
  EXPECT_EQ(s.Describe(), "ntracks>=2 | shower_start>=5 | n3_fraction<=0.04");
  EXPECT_TRUE(s.Tags(Row("pi-", 2, 0, 50)));   // tracks
  EXPECT_TRUE(s.Tags(Row("pi-", 1, 5, 50)));   // start at the cut
  EXPECT_TRUE(s.Tags(Row("pi-", 0, 0, 4)));    // n3 fraction at the cut
  EXPECT_FALSE(s.Tags(Row("e-", 1, 4, 5)));    // none
  EXPECT_EQ(RocSelection{}.Describe(), "none");
  EXPECT_FALSE(RocSelection{}.Tags(Row("pi-", 9, 9, 0)));
}

TEST(SeparationRoc, KnownPointsWithWilsonBounds) {
  const std::vector<EventFeatures> v = Sample();
  const RocResult r = ComputeRoc(v, {}, SeparationConfig{}, RocConfig{});
  ASSERT_EQ(r.energies.size(), 1u);
  const RocEnergy& e = r.energies[0];
  EXPECT_EQ(e.electrons, 100);
  EXPECT_EQ(e.hadrons, 100);

  const RocPoint& t1 = Find(e, "ntracks>=1");
  EXPECT_EQ(t1.selection.family, "tracks");
  EXPECT_EQ(t1.electron_rejection.pass, 98);
  EXPECT_DOUBLE_EQ(t1.electron_rejection.value, 0.98);
  EXPECT_NEAR(t1.electron_rejection.error, std::sqrt(0.98 * 0.02 / 100), 1e-12);
  EXPECT_DOUBLE_EQ(t1.hadron_efficiency.value, 0.80);
  EXPECT_NEAR(t1.hadron_efficiency.error, 0.04, 1e-12);

  const RocPoint& ss5 = Find(e, "shower_start>=5");
  EXPECT_DOUBLE_EQ(ss5.electron_rejection.value, 1.0);
  EXPECT_DOUBLE_EQ(ss5.hadron_efficiency.value, 0.94);
  // At p = 1 the binomial error vanishes; the 68 % Wilson bound is n/(n + 1) = 1/1.01.
  EXPECT_EQ(ss5.electron_rejection.error, 0);
  EXPECT_NEAR(ss5.electron_rejection.lower, 1 / 1.01, 1e-12);
  EXPECT_DOUBLE_EQ(Find(e, "shower_start>=4").electron_rejection.value, 0.99);

  EXPECT_DOUBLE_EQ(Find(e, "n3_fraction<=0.03").hadron_efficiency.value, 0.96);
  const RocPoint& all3 = Find(e, "ntracks>=1 | shower_start>=5 | n3_fraction<=0.03");
  EXPECT_EQ(all3.selection.family, "tracks|shower_start|n3_fraction");
  EXPECT_DOUBLE_EQ(all3.electron_rejection.value, 0.98);
  EXPECT_DOUBLE_EQ(all3.hadron_efficiency.value, 1.0);
  EXPECT_DOUBLE_EQ(Find(e, "ntracks>=2 | shower_start>=5").hadron_efficiency.value, 0.94);

  // The cut values of n3/nhit are the sample's own: 0.03, 0.08 and 0.09 only.
  int fraction_points = 0;
  for (const RocPoint& p : e.points) fraction_points += p.selection.family == "n3_fraction";
  EXPECT_EQ(fraction_points, 3);
}

TEST(SeparationRoc, BestPointPerTarget) {
  const RocResult r = ComputeRoc(Sample(), {}, SeparationConfig{}, RocConfig{});
  ASSERT_EQ(r.best.size(), 2u);
  EXPECT_FALSE(r.independent_tuning);
  // ≥ 0.99: the highest efficiency is 0.96 (n3/nhit ≤ 0.03 alone, rejection 1; also
  // "ntracks>=2 | n3_fraction<=0.03", later and with the same condition count).
  ASSERT_TRUE(r.best[0].found);
  EXPECT_EQ(r.best[0].rejection_target, 0.99);
  EXPECT_EQ(r.best[0].measured.selection.Describe(), "n3_fraction<=0.03");
  EXPECT_DOUBLE_EQ(r.best[0].measured.hadron_efficiency.value, 0.96);
  // ≥ 0.97: every π− tagged; of the start cuts 1 … 6 with the same efficiency, 5 and 6 keep
  // the late electron out (rejection 0.98 over 0.97), and 5 comes first.
  ASSERT_TRUE(r.best[1].found);
  EXPECT_EQ(r.best[1].measured.selection.Describe(),
            "ntracks>=1 | shower_start>=5 | n3_fraction<=0.03");
  EXPECT_DOUBLE_EQ(r.best[1].measured.electron_rejection.value, 0.98);
  EXPECT_DOUBLE_EQ(r.best[1].measured.hadron_efficiency.value, 1.0);

  RocConfig strict;
  strict.rejection_targets = {0.999999};
  const RocResult s = ComputeRoc(Sample(), {}, SeparationConfig{}, strict);
  ASSERT_TRUE(s.best[0].found);  // rejection 1 is reachable
  EXPECT_DOUBLE_EQ(s.best[0].measured.electron_rejection.value, 1.0);
}

TEST(SeparationRoc, BestRocPointTiesAndNone) {
  std::vector<RocPoint> pts(3);
  pts[0].electron_rejection = BinomialFraction(95, 100);
  pts[0].hadron_efficiency = BinomialFraction(99, 100);
  pts[1].electron_rejection = BinomialFraction(98, 100);
  pts[1].hadron_efficiency = BinomialFraction(90, 100);
  pts[1].selection.conditions.resize(2);
  pts[2].electron_rejection = BinomialFraction(98, 100);
  pts[2].hadron_efficiency = BinomialFraction(90, 100);
  pts[2].selection.conditions.resize(1);
  EXPECT_EQ(BestRocPoint(pts, 0.9), &pts[0]);
  EXPECT_EQ(BestRocPoint(pts, 0.97), &pts[2]);  // the simpler of two equal points
  EXPECT_EQ(BestRocPoint(pts, 0.99), nullptr);
}

TEST(SeparationRoc, ChosenOnTuningMeasuredElsewhere) {
  // Chosen on Sample(), measured on a sample whose 10 late pions fail every condition.
  const RocResult r = ComputeRoc(Sample(true), Sample(), SeparationConfig{}, RocConfig{});
  EXPECT_TRUE(r.independent_tuning);
  ASSERT_EQ(r.best.size(), 2u);
  const RocBest& b = r.best[1];
  ASSERT_TRUE(b.found);
  EXPECT_EQ(b.chosen.selection.Describe(), "ntracks>=1 | shower_start>=5 | n3_fraction<=0.03");
  EXPECT_EQ(b.measured.selection.Describe(), b.chosen.selection.Describe());
  EXPECT_DOUBLE_EQ(b.chosen.hadron_efficiency.value, 1.0);
  EXPECT_DOUBLE_EQ(b.measured.hadron_efficiency.value, 0.90);
  EXPECT_DOUBLE_EQ(b.measured.electron_rejection.value, 0.98);
}

TEST(SeparationRoc, ConfigValidation) {
  RocConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.max_tracks = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = RocConfig{};
  c.fraction_cuts = 1;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = RocConfig{};
  c.rejection_targets = {0.99, 1.0};
  try {
    c.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rejection target must be in (0, 1), got 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(SeparationRoc, EnergiesNeedBothSpecies) {
  std::vector<EventFeatures> v = Sample();
  EventFeatures lone = Row("e-", 0, 0, 8);
  lone.energy_gev = 30;
  v.push_back(lone);
  const RocResult r = ComputeRoc(v, {}, SeparationConfig{}, RocConfig{});
  ASSERT_EQ(r.energies.size(), 1u);
  EXPECT_EQ(r.energies[0].energy_gev, 10);
}

}  // namespace
}  // namespace sdhcal::report
