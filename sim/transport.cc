#include "sim/transport.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace sdhcal::sim {

int NextPlane(double z, double dz, double pitch) {
  const double u = z / pitch;
  if (dz > 0) return static_cast<int>(std::floor(u + 1e-9)) + 1;
  if (dz < 0) return static_cast<int>(std::ceil(u - 1e-9)) - 1;
  return INT_MIN;
}

TransportResult TransportCharged(const TransportContext& ctx, Vec3 pos, Vec3 dir,
                                 double kinetic_gev, int32_t segment, Rng& rng,
                                 std::vector<GapCrossing>* crossings) {
  const Geometry& g = *ctx.geometry;
  const RangeTable& table = *ctx.range;
  const double pitch = g.layer_pitch_cm;
  const double f = g.absorber_cm / pitch;  // steel per unit length of the stack
  const double x0 = ctx.material->x0_cm;
  const int nk = g.n_layers;
  const double mass = table.mass();
  const double x_lo = -ctx.lateral_margin_cm, x_hi = g.WidthX() + ctx.lateral_margin_cm;
  const double y_lo = -ctx.lateral_margin_cm, y_hi = g.WidthY() + ctx.lateral_margin_cm;
  const double max_step = 3.0 * pitch;  // 3D step cap for particles nearly parallel to gaps

  TransportResult r;
  double to_interaction = ctx.lambda_cm > 0 ? rng.Exponential() * ctx.lambda_cm
                                            : std::numeric_limits<double>::infinity();
  double t = kinetic_gev;
  auto finish = [&](Fate fate) {
    r.fate = fate;
    r.end = pos;
    r.dir = dir;
    r.kinetic_gev = fate == Fate::kStopped ? 0.0 : t;
    return r;
  };
  // A particle outside the stack (before the front face or after the last gap) leaves at once.
  const double z_front = std::min(0.0, ctx.z_front_cm);
  if (pos.z < z_front - 1e-9 || pos.z > (nk - 1) * pitch + 1e-9) return finish(Fate::kEscaped);
  if (!(t > table.kinetic_floor())) return finish(Fate::kStopped);

  for (int guard = 0; guard < 100000; ++guard) {
    const int k_next = NextPlane(pos.z, dir.z, pitch);
    double s = max_step;
    bool reaches_plane = false;
    if (k_next != INT_MIN) {
      const double d = (k_next * pitch - pos.z) / dir.z;
      if (d <= max_step) {
        s = d;
        reaches_plane = true;
      }
    }
    const double steel = f * s;
    const double range = table.Range(t);
    const double p = std::sqrt(t * (t + 2.0 * mass));
    const double beta = p / (t + mass);

    // What ends first: the interaction, the range, or the step?
    double steel_taken = steel;
    Fate fate = Fate::kEscaped;
    bool ends = false;
    if (to_interaction < steel && to_interaction < range) {
      steel_taken = to_interaction;
      fate = Fate::kInteracted;
      ends = true;
    } else if (range < steel) {
      steel_taken = range;
      fate = Fate::kStopped;
      ends = true;
    }
    const double s_taken = ends ? steel_taken / f : s;

    // Multiple scattering over the step: correlated angle and lateral displacement per
    // projected plane (PDG RPP eq. 34.20).
    Vec3 new_dir = dir;
    Vec3 displacement = dir * s_taken;
    if (ctx.multiple_scattering) {
      const double theta0 = HighlandTheta0(p, beta, steel_taken / x0);
      if (theta0 > 0) {
        Vec3 e1, e2;
        OrthonormalBasis(dir, &e1, &e2);
        const double a1 = rng.Normal(), a2 = rng.Normal(), b1 = rng.Normal(), b2 = rng.Normal();
        const double tx = theta0 * a2, ty = theta0 * b2;
        const double yx = s_taken * theta0 * (a1 * 0.28867513459481287 + a2 * 0.5);
        const double yy = s_taken * theta0 * (b1 * 0.28867513459481287 + b2 * 0.5);
        new_dir = (dir + e1 * tx + e2 * ty).Unit();
        displacement = displacement + e1 * yx + e2 * yy;
      }
    }
    to_interaction -= steel_taken;
    t = ends && fate == Fate::kStopped ? 0.0 : table.KineticAtRange(range - steel_taken);
    if (ends) {
      pos = pos + displacement;
      dir = new_dir;
      return finish(fate);
    }
    pos = pos + displacement;
    if (reaches_plane) pos.z = k_next * pitch;  // land exactly on the plane
    dir = new_dir;
    if (pos.x < x_lo || pos.x > x_hi || pos.y < y_lo || pos.y > y_hi) {
      return finish(Fate::kEscaped);
    }
    if (reaches_plane) {
      if (k_next >= nk || k_next * pitch < z_front - 1e-9) return finish(Fate::kEscaped);
      if (k_next < 0) {  // a passive plane of the front absorber
        if (dir.z < 0 && k_next * pitch <= z_front + 1e-9) return finish(Fate::kEscaped);
        if (!(t > table.kinetic_floor())) return finish(Fate::kStopped);
        continue;
      }
      const double path_factor = std::min(ctx.max_path_factor, 1.0 / std::fabs(dir.z));
      const double ion = table.RelativeDedx(std::max(t, table.kinetic_floor() * 1.0001));
      crossings->push_back({segment, k_next, static_cast<float>(pos.x),
                            static_cast<float>(pos.y), static_cast<float>(ion * path_factor)});
      if (r.first_layer < 0) r.first_layer = k_next;
      r.first_layer = std::min(r.first_layer, k_next);
      r.last_layer = std::max(r.last_layer, k_next);
      ++r.crossings;
      // Leaving through the first or last gap: there is no material beyond.
      if ((k_next == nk - 1 && dir.z > 0) ||
          (k_next == 0 && dir.z < 0 && z_front > -1e-9)) {
        return finish(Fate::kEscaped);
      }
    }
    if (!(t > table.kinetic_floor())) return finish(Fate::kStopped);
  }
  return finish(Fate::kStopped);
}

}  // namespace sdhcal::sim
