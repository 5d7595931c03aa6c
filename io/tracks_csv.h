// Tracks CSV (SPEC §7): one row per reconstructed track, header
// run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,theta_p,rho_p,
// length_cm,length_lambda,angle_deg,chi2ndf_x,chi2ndf_y,quality
// θ and θ′ in radians, ρ and ρ′ in cm (the peak bin centres), quality 0 or 1. χ²/ndf is
// "inf" when ndf ≤ 0.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>


namespace sdhcal {

/// One row of the tracks CSV.
struct TrackRecord {
  int64_t run = 0;
  uint64_t event = 0;
  int track = 0;          ///< 0-based index of the track in its event
  int nclusters = 0;
  int nhits = 0;
  int first_layer = 0;
  int last_layer = 0;
  double theta = 0;       ///< radians
  double rho = 0;         ///< cm
  double theta_p = 0;     ///< radians
  double rho_p = 0;       ///< cm
  double length_cm = 0;
  double length_lambda = 0;
  double angle_deg = 0;   ///< ψ, degrees
  double chi2ndf_x = 0;
  double chi2ndf_y = 0;
  bool quality = false;
  bool operator==(const TrackRecord&) const = default;
};

/// The column names of the tracks CSV, in order.
const std::vector<std::string>& TrackColumns();

/// Streams rows to `path` through a temporary file; Close() renames it into place.
/// Destroying an unclosed writer leaves nothing behind. Throws OutputError on I/O failure.
class TracksWriter {
 public:
  explicit TracksWriter(const std::string& path);
  ~TracksWriter();
  TracksWriter(const TracksWriter&) = delete;
  TracksWriter& operator=(const TracksWriter&) = delete;
  void Write(const TrackRecord& row);
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a tracks CSV row by row (streaming), calling `fn` for each. Throws InputError
/// ("file:line: reason") for a missing file, a wrong header or a malformed row.
void ReadTracks(const std::string& path, const std::function<void(const TrackRecord&)>& fn);

}  // namespace sdhcal
