// Issue 16, class 7: the track-count distribution of `separation` has one bin per count, so
// its memory and its outputs are bounded by kMaxSeparationTracks, not by the input (one row
// with ntracks = 1e8 ran for minutes at 5 GB and wrote 3 GB).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/separation.h"

namespace sdhcal::report {
namespace {

std::vector<EventFeatures> Sample(int ntracks) {
  std::vector<EventFeatures> rows(2);
  for (size_t n = 0; n < rows.size(); ++n) {
    rows[n].run = 7;
    rows[n].event = n;
    rows[n].particle = n == 0 ? "e-" : "pi-";
    rows[n].energy_gev = 10;
    rows[n].nhit = rows[n].n1 = 5000;
    rows[n].ntracks = n == 0 ? 0 : ntracks;
  }
  return rows;
}

TEST(SeparationLimitsTest, TrackCountsUpToTheLimit) {
  const SeparationResult r = ComputeSeparation(Sample(kMaxSeparationTracks));
  const TrackCountSample* pions = r.Find("pi-", 10);
  ASSERT_NE(pions, nullptr);
  EXPECT_EQ(pions->counts.size(), static_cast<size_t>(kMaxSeparationTracks) + 1);
  try {
    ComputeSeparation(Sample(kMaxSeparationTracks + 1));
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "separation: event 1 of run 7 has 1001 HT tracks, outside 0 … 1000 (a "
                 "corrupt features row?)");
  }
  EXPECT_THROW(ComputeSeparation(Sample(-1)), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal::report
