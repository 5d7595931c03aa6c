// The ρ axis that covers a detector (issue 33: a raw run's 55 layers): DetectorRhoSpan and
// CoverDetector against the validation that refuses an axis too short.
#include "reco/reco_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sdhcal {
namespace {

TEST(RecoConfig, DefaultAxisCoversThePrototypeUnchanged) {
  const Geometry g;  // 48 layers
  HoughConfig h;
  const HoughConfig before = h;
  CoverDetector(g, &h);
  EXPECT_EQ(h.rho_min_cm, before.rho_min_cm);
  EXPECT_EQ(h.rho_max_cm, before.rho_max_cm);
}

TEST(RecoConfig, CoverDetectorWidensByWholeBinsUntilTheAxisCovers) {
  Geometry g;
  g.n_layers = 55;
  RecoConfig c;
  EXPECT_THROW(c.Validate(g), std::invalid_argument);
  const RhoSpan span = DetectorRhoSpan(g, c.hough.n_theta);
  CoverDetector(g, &c.hough);
  EXPECT_NO_THROW(c.Validate(g));
  EXPECT_GT(c.hough.rho_max_cm, span.hi);
  EXPECT_LE(c.hough.rho_max_cm - c.hough.rho_bin_cm, span.hi);  // the least whole bins
  const double bins = (c.hough.rho_max_cm - RecoConfig{}.hough.rho_max_cm) / c.hough.rho_bin_cm;
  EXPECT_EQ(bins, std::round(bins));
  EXPECT_LE(c.hough.rho_min_cm, span.lo);
  // Run 726353 (docs/RAW_DAQ.md): [-150, 173) cm.
  EXPECT_EQ(c.hough.rho_min_cm, -150);
  EXPECT_EQ(c.hough.rho_max_cm, 173);
}

TEST(RecoConfig, RhoSpanOfTheCornersAtTheSamples) {
  Geometry g;
  g.n_layers = 2;  // z in [0, pitch]
  const RhoSpan span = DetectorRhoSpan(g, 2);  // θ = 0 and π/2
  EXPECT_DOUBLE_EQ(span.lo, 0);
  EXPECT_DOUBLE_EQ(span.hi, std::max(g.layer_pitch_cm, std::max(g.WidthX(), g.WidthY())));
}

}  // namespace
}  // namespace sdhcal
