// Per-event features (SPEC §3.9): the input of calibration and reporting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sdhcal {

/// One row of the features CSV. Hit counts split by highest threshold (1, 2, 3);
/// "ht" counts are the hits of Hough-transform track clusters. shower_start is a 0-based
/// layer, or -1 when no shower start was found.
struct EventFeatures {
  int64_t run = 0;
  uint64_t event = 0;
  std::string particle;   ///< "pi-", "e-", "mu-" (from the run metadata), may be empty
  double energy_gev = 0;  ///< beam energy, GeV
  int nhit = 0, n1 = 0, n2 = 0, n3 = 0;
  int nht = 0, nht1 = 0, nht2 = 0, nht3 = 0;
  int ntracks = 0;
  int shower_start = -1;
  /// Further columns after the SPEC's fixed ones, in file order (names in FeaturesTable).
  std::vector<double> extra;

  /// N′_t = N_t − N_HT,t: hits of threshold t outside track clusters.
  int n1_prime() const { return n1 - nht1; }
  int n2_prime() const { return n2 - nht2; }
  int n3_prime() const { return n3 - nht3; }
};

/// The fixed column names of the features CSV, in order.
inline const std::vector<std::string>& FeatureColumns() {
  static const std::vector<std::string> cols = {
      "run", "event", "particle", "energy_gev", "nhit", "n1", "n2", "n3",
      "nht", "nht1", "nht2", "nht3", "ntracks", "shower_start"};
  return cols;
}

}  // namespace sdhcal
