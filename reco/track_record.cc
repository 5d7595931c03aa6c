#include "reco/track_record.h"

#include <numbers>

namespace sdhcal {

TrackRecord MakeTrackRecord(int64_t run, uint64_t event, int index, const Track& t) {
  TrackRecord r;
  r.run = run;
  r.event = event;
  r.track = index;
  r.nclusters = t.n_clusters;
  r.nhits = t.n_hits;
  r.first_layer = t.first_layer;
  r.last_layer = t.last_layer;
  r.theta = t.theta;
  r.rho = t.rho_cm;
  r.theta_p = t.theta_p;
  r.rho_p = t.rho_p_cm;
  r.length_cm = t.length_cm;
  r.length_lambda = t.length_lambda;
  r.angle_deg = t.angle_rad * 180.0 / std::numbers::pi;
  r.chi2ndf_x = t.fit.x.Chi2PerNdf();
  r.chi2ndf_y = t.fit.y.Chi2PerNdf();
  r.quality = t.quality;
  return r;
}

}  // namespace sdhcal
