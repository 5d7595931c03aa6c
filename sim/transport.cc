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

namespace {

// Multiple scattering over a step of length s (cm) with Highland width theta0: correlated
// angle and lateral displacement per projected plane (PDG RPP eq. 34.20).
void Scatter(double theta0, double s, Rng& rng, Vec3* dir, Vec3* displacement) {
  if (!(theta0 > 0)) return;
  Vec3 e1, e2;
  OrthonormalBasis(*dir, &e1, &e2);
  const double a1 = rng.Normal(), a2 = rng.Normal(), b1 = rng.Normal(), b2 = rng.Normal();
  const double tx = theta0 * a2, ty = theta0 * b2;
  const double yx = s * theta0 * (a1 * 0.28867513459481287 + a2 * 0.5);
  const double yy = s * theta0 * (b1 * 0.28867513459481287 + b2 * 0.5);
  *dir = (*dir + e1 * tx + e2 * ty).Unit();
  *displacement = *displacement + e1 * yx + e2 * yy;
}

// Shortens *s (the step cap on entry) to the distance to plane k_next when that is closer;
// returns whether the step reaches the plane.
bool StepToPlane(double z, double dz, int k_next, double pitch, double* s) {
  if (k_next == INT_MIN) return false;
  const double d = (k_next * pitch - z) / dz;
  if (d > *s) return false;
  *s = d;
  return true;
}

// What ends first over a step of `steel` cm of steel: the interaction, the range, or the step.
struct StepEnd {
  double steel;  // steel actually crossed, cm
  Fate fate;     // kInteracted or kStopped when the step ends the particle
  bool ends;
};
StepEnd FirstEnd(double steel, double to_interaction, double range) {
  if (to_interaction < steel && to_interaction < range) {
    return {to_interaction, Fate::kInteracted, true};
  }
  if (range < steel) return {range, Fate::kStopped, true};
  return {steel, Fate::kEscaped, false};
}

// The crossing of gap k at pos, with the ionisation of kinetic energy t along dir.
void RecordCrossing(const TransportContext& ctx, int32_t segment, int k, const Vec3& pos,
                    const Vec3& dir, double t, std::vector<GapCrossing>* crossings,
                    TransportResult* r) {
  const RangeTable& table = *ctx.range;
  const double path_factor = std::min(ctx.max_path_factor, 1.0 / std::fabs(dir.z));
  const double ion = table.RelativeDedx(std::max(t, table.kinetic_floor() * 1.0001));
  crossings->push_back({segment, k, static_cast<float>(pos.x), static_cast<float>(pos.y),
                        static_cast<float>(ion * path_factor)});
  if (r->first_layer < 0) r->first_layer = k;
  r->first_layer = std::min(r->first_layer, k);
  r->last_layer = std::max(r->last_layer, k);
  ++r->crossings;
}

}  // namespace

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
    const bool reaches_plane = StepToPlane(pos.z, dir.z, k_next, pitch, &s);
    const double steel = f * s;
    const double range = table.Range(t);
    const double p = std::sqrt(t * (t + 2.0 * mass));
    const double beta = p / (t + mass);
    const StepEnd end = FirstEnd(steel, to_interaction, range);
    const double steel_taken = end.steel;
    const Fate fate = end.fate;
    const bool ends = end.ends;
    const double s_taken = ends ? steel_taken / f : s;

    Vec3 new_dir = dir;
    Vec3 displacement = dir * s_taken;
    if (ctx.multiple_scattering) {
      Scatter(HighlandTheta0(p, beta, steel_taken / x0), s_taken, rng, &new_dir, &displacement);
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
      RecordCrossing(ctx, segment, k_next, pos, dir, t, crossings, &r);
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
