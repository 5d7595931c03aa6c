#include "sim/digitizer.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sdhcal::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Integral of the induction kernel d / (2π (r² + d²)^{3/2}) over [0, X] × [0, Y] (signed).
double Quadrant(double x, double y, double d) {
  return std::atan(x * y / (d * std::sqrt(x * x + y * y + d * d))) / kTwoPi;
}

double RectangleFraction(double x1, double x2, double y1, double y2, double d) {
  return Quadrant(x2, y2, d) - Quadrant(x1, y2, d) - Quadrant(x2, y1, d) + Quadrant(x1, y1, d);
}

}  // namespace

Digitizer::Digitizer(const DigitizerConfig& config, const Geometry& geometry)
    : config_(config), geometry_(geometry) {
  const int nk = geometry.n_layers;
  asics_per_layer_ = geometry.AsicsPerLayer();
  if (!(config.efficiency >= 0.0 && config.efficiency <= 1.0)) {
    throw std::invalid_argument("efficiency must be in [0, 1]");
  }
  if (!(config.charge_mean_pc > 0.0) || !(config.polya_shape > 0.0)) {
    throw std::invalid_argument("avalanche charge mean and Polya shape must be positive");
  }
  if (config.table_cells < 2 || config.table_cells > 256) {
    throw std::invalid_argument("table_cells must be in 2 … 256");
  }
  if (!(config.noise_hits_per_event >= 0.0)) {
    throw std::invalid_argument("noise hits per event must be >= 0");
  }
  layer_eff_.assign(nk, config.efficiency);
  for (const auto& [k, e] : config.layer_efficiency) {
    if (k < 0 || k >= nk) {
      throw std::invalid_argument("layer efficiency: layer " + std::to_string(k) + " outside 0 … " +
                                  std::to_string(nk - 1));
    }
    if (!(e >= 0.0 && e <= 1.0)) {
      throw std::invalid_argument("layer efficiency of layer " + std::to_string(k) +
                                  " must be in [0, 1]");
    }
    layer_eff_[k] = e;
  }
  dead_.assign(static_cast<size_t>(nk) * asics_per_layer_, 0);
  for (const auto& [k, a] : config.dead_asics) {
    if (k < 0 || k >= nk || a < 0 || a >= asics_per_layer_) {
      throw std::invalid_argument("dead ASIC " + std::to_string(k) + ":" + std::to_string(a) +
                                  " outside layers 0 … " + std::to_string(nk - 1) + ", ASICs 0 … " +
                                  std::to_string(asics_per_layer_ - 1));
    }
    dead_[static_cast<size_t>(k) * asics_per_layer_ + a] = 1;
  }

  // Solve the induction width for the requested single-MIP multiplicity (bisection; the
  // multiplicity grows with the width over the searched range).
  const double target = config.mip_multiplicity;
  double lo = 1e-4, hi = 0.45 * geometry.pad_pitch_cm;
  double m_lo, m_hi, p;
  MipResponse(lo, 1.0, &m_lo, &p);
  MipResponse(hi, 1.0, &m_hi, &p);
  if (!(target >= m_lo && target <= m_hi)) {
    throw std::invalid_argument("MIP pad multiplicity " + std::to_string(target) +
                                " is not reachable (range " + std::to_string(m_lo) + " … " +
                                std::to_string(m_hi) + " for these thresholds and charges)");
  }
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    double m;
    MipResponse(mid, 1.0, &m, &p);
    (m < target ? lo : hi) = mid;
  }
  width_cm_ = 0.5 * (lo + hi);
  inv_pitch_ = 1.0 / geometry.pad_pitch_cm;
  gamma_scale_ = config.charge_mean_pc / config.polya_shape;
  MipResponse(width_cm_, 1.0, &calibrated_multiplicity_, &p_detect_);
  avalanche_prob_.resize(nk);
  for (int k = 0; k < nk; ++k) {
    avalanche_prob_[k] = p_detect_ > 0 ? std::min(1.0, layer_eff_[k] / p_detect_) : 1.0;
  }
  BuildTable(width_cm_, &table_);
  if (config.beam_gain_loss > 0) BuildGainMap();
  const size_t cells = table_.size() / 9;
  share_begin_.assign(cells + 1, 0);
  for (size_t c = 0; c < cells; ++c) {
    share_begin_[c] = static_cast<uint32_t>(shares_.size());
    for (int n = 0; n < 9; ++n) {
      const float f = table_[c * 9 + n];
      if (f >= config.min_fraction) {
        shares_.push_back({static_cast<int8_t>(n % 3 - 1), static_cast<int8_t>(n / 3 - 1), f});
      }
    }
  }
  share_begin_[cells] = static_cast<uint32_t>(shares_.size());
}

void Digitizer::BuildTable(double width_cm, std::vector<float>* table) const {
  const int n = config_.table_cells;
  const double pitch = geometry_.pad_pitch_cm, half_gap = 0.5 * config_.pad_gap_cm;
  table->assign(static_cast<size_t>(n) * n * 9, 0.f);
  for (int cy = 0; cy < n; ++cy) {
    const double fy = (cy + 0.5) / n;
    for (int cx = 0; cx < n; ++cx) {
      const double fx = (cx + 0.5) / n;
      float* out = &(*table)[(static_cast<size_t>(cy) * n + cx) * 9];
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const double x1 = (di - fx) * pitch + half_gap, x2 = (di + 1 - fx) * pitch - half_gap;
          const double y1 = (dj - fy) * pitch + half_gap, y2 = (dj + 1 - fy) * pitch - half_gap;
          out[(dj + 1) * 3 + (di + 1)] =
              static_cast<float>(RectangleFraction(x1, x2, y1, y2, width_cm));
        }
      }
    }
  }
}

void Digitizer::MipResponse(double width_cm, double gain, double* multiplicity,
                            double* p_detect) const {
  std::vector<float> table;
  BuildTable(width_cm, &table);
  const double k = config_.polya_shape;
  const double scale = gain * config_.charge_mean_pc / k;  // gamma scale θ
  const double thr = geometry_.thresholds_pc[0];
  double sum_m = 0, sum_p = 0;
  const size_t cells = table.size() / 9;
  for (size_t c = 0; c < cells; ++c) {
    double f_max = 0;
    for (int n = 0; n < 9; ++n) {
      const double f = table[c * 9 + n];
      if (f <= 0 || f < config_.min_fraction) continue;
      f_max = std::max(f_max, f);
      sum_m += GammaQ(k, thr / (f * scale));
    }
    if (f_max > 0) sum_p += GammaQ(k, thr / (f_max * scale));
  }
  *p_detect = sum_p / cells;
  *multiplicity = sum_p > 0 ? sum_m / sum_p : 0.0;
}

void Digitizer::BuildGainMap() {
  const Geometry& g = geometry_;
  const int nx = g.n_pads_x, ny = g.n_pads_y;
  const double ax = config_.beam_axis_x_cm.value_or(0.5 * g.WidthX());
  const double ay = config_.beam_axis_y_cm.value_or(0.5 * g.WidthY());
  // P(detect) is smooth in the gain: tabulated on a fine grid and interpolated per pad.
  constexpr int kGrid = 32;
  const double g_min = 1.0 - config_.beam_gain_loss;
  std::vector<double> detect(kGrid + 1);
  for (int n = 0; n <= kGrid; ++n) {
    double m = 0;
    MipResponse(width_cm_, g_min + (1.0 - g_min) * n / kGrid, &m, &detect[n]);
  }
  pad_gain_.resize(static_cast<size_t>(nx) * ny);
  pad_detect_.resize(pad_gain_.size());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double r = std::hypot((i + 0.5) * g.pad_pitch_cm - ax, (j + 0.5) * g.pad_pitch_cm - ay);
      const double gain = 1.0 - config_.beam_gain_loss * std::exp(-r / config_.beam_gain_radius_cm);
      const double u = std::clamp((gain - g_min) / (1.0 - g_min) * kGrid, 0.0, double{kGrid});
      const int n = std::min(kGrid - 1, static_cast<int>(u));
      const size_t index = static_cast<size_t>(j) * nx + i;
      pad_gain_[index] = static_cast<float>(gain);
      pad_detect_[index] = static_cast<float>(detect[n] + (u - n) * (detect[n + 1] - detect[n]));
    }
  }
}

void DigitizerScratch::Touch(int32_t index) {
  const int32_t w = index >> 6;
  touched_bits[w] |= uint64_t{1} << (index & 63);
  lo_word = std::min(lo_word, w);
  hi_word = std::max(hi_word, w);
}

void Digitizer::Digitize(const std::vector<GapCrossing>& crossings, Rng& rng,
                         DigitizerScratch* scratch, std::vector<Hit>* hits,
                         double efficiency_factor) const {
  const Geometry& g = geometry_;
  if (scratch->pads.size() != static_cast<size_t>(g.NumPads())) {
    scratch->pads.assign(g.NumPads(), DigitizerScratch::Pad{});
    scratch->touched_bits.assign((g.NumPads() + 63) / 64, 0);
  }
  scratch->lo_word = INT32_MAX;
  scratch->hi_word = -1;
  OrderByLayer(crossings, scratch);
  for (const int32_t n : scratch->order) {
    Avalanche(crossings[n], efficiency_factor, rng, scratch);
  }
  AddNoise(rng, scratch);
  CollectHits(scratch, hits);
}

void Digitizer::OrderByLayer(const std::vector<GapCrossing>& crossings,
                             DigitizerScratch* scratch) const {
  // Process the crossings layer by layer (stable, so each segment's crossings stay
  // contiguous within a layer): the pads touched together then share one layer's slab of
  // the scratch table, which stays in cache.
  const int nk = geometry_.n_layers;
  auto& order = scratch->order;
  auto& start = scratch->layer_start;
  start.assign(nk + 2, 0);
  for (const GapCrossing& c : crossings) {
    if (c.layer >= 0 && c.layer < nk) ++start[c.layer + 2];
  }
  for (int k = 0; k < nk; ++k) start[k + 2] += start[k + 1];
  order.resize(start[nk + 1]);
  for (size_t n = 0; n < crossings.size(); ++n) {
    const int k = crossings[n].layer;
    if (k >= 0 && k < nk) order[start[k + 1]++] = static_cast<int32_t>(n);
  }
}

void Digitizer::Avalanche(const GapCrossing& c, double efficiency_factor, Rng& rng,
                          DigitizerScratch* scratch) const {
  const Geometry& g = geometry_;
  const int nx = g.n_pads_x, ny = g.n_pads_y;
  const int n_cells = config_.table_cells;
  const double u = c.x_cm * inv_pitch_, v = c.y_cm * inv_pitch_;
  const double fi = std::floor(u), fj = std::floor(v);
  // Under the beam the charge is smaller and the avalanche more likely, so that a crossing is
  // detected with the layer's efficiency on average over a pad wherever it is.
  double factor = 1.0, p_avalanche = avalanche_prob_[c.layer];
  if (!pad_gain_.empty()) {
    const size_t pad = static_cast<size_t>(std::clamp(fj, 0.0, ny - 1.0)) * nx +
                       static_cast<size_t>(std::clamp(fi, 0.0, nx - 1.0));
    factor = pad_gain_[pad];
    p_avalanche = std::min(1.0, layer_eff_[c.layer] / std::max(1e-9, double{pad_detect_[pad]}));
  }
  // × 1.0 is exact: without a spill loss the comparison, hence the events, are unchanged.
  if (rng.Uniform() >= p_avalanche * efficiency_factor) return;  // inefficient
  if (fi < -1 || fj < -1 || fi > nx || fj > ny) return;
  const int i = static_cast<int>(fi), j = static_cast<int>(fj);
  const int cx = std::min(n_cells - 1, static_cast<int>((u - fi) * n_cells));
  const int cy = std::min(n_cells - 1, static_cast<int>((v - fj) * n_cells));
  if (c.ionisation != 1.f) {
    factor *= std::min(config_.max_charge_factor,
                       std::pow(static_cast<double>(c.ionisation), config_.ionisation_exponent));
  }
  const float q = static_cast<float>(rng.Gamma(config_.polya_shape) * gamma_scale_ * factor);
  const size_t cell = static_cast<size_t>(cy) * n_cells + cx;
  const int32_t layer_base = c.layer * ny * nx;
  auto& pads = scratch->pads;
  for (uint32_t s = share_begin_[cell]; s < share_begin_[cell + 1]; ++s) {
    const Share& sh = shares_[s];
    const int ii = i + sh.di, jj = j + sh.dj;
    if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
    const float dq = q * sh.fraction;
    const int32_t index = layer_base + jj * nx + ii;
    DigitizerScratch::Pad& p = pads[index];
    if (p.current_seg == -2) {
      scratch->Touch(index);
      p.current_seg = c.segment;
      p.current_q = dq;
    } else if (p.current_seg == c.segment) {
      p.current_q += dq;
    } else {
      p.current_seg = c.segment;
      p.current_q = dq;
    }
    p.charge += dq;
    if (p.current_q > p.best_q) {
      p.best_q = p.current_q;
      p.best_seg = p.current_seg;
    }
  }
}

void Digitizer::AddNoise(Rng& rng, DigitizerScratch* scratch) const {
  // Noise: uniformly random pads fire at the first threshold.
  const Geometry& g = geometry_;
  const int nx = g.n_pads_x, ny = g.n_pads_y, nk = g.n_layers;
  const int64_t n_noise = rng.Poisson(config_.noise_hits_per_event);
  for (int64_t n = 0; n < n_noise; ++n) {
    const int i = std::min(nx - 1, static_cast<int>(rng.Uniform() * nx));
    const int j = std::min(ny - 1, static_cast<int>(rng.Uniform() * ny));
    const int k = std::min(nk - 1, static_cast<int>(rng.Uniform() * nk));
    const int32_t index = (k * ny + j) * nx + i;
    DigitizerScratch::Pad& p = scratch->pads[index];
    if (p.current_seg == -2) {
      scratch->Touch(index);
      p.current_seg = -1;
    }
    p.noise = true;
  }
}

void Digitizer::CollectHits(DigitizerScratch* scratch, std::vector<Hit>* hits) const {
  // Walk the touched pads in PadIndex order, i.e. sorted by (k, j, i), and reset them.
  const Geometry& g = geometry_;
  const int nx = g.n_pads_x, ny = g.n_pads_y;
  const float t1 = static_cast<float>(g.thresholds_pc[0]);
  const float t2 = static_cast<float>(g.thresholds_pc[1]);
  const float t3 = static_cast<float>(g.thresholds_pc[2]);
  auto& bits = scratch->touched_bits;
  hits->clear();
  for (int32_t w = scratch->lo_word; w <= scratch->hi_word; ++w) {
    uint64_t word = bits[w];
    bits[w] = 0;
    while (word) {
      const int32_t index = (w << 6) + std::countr_zero(word);
      word &= word - 1;
      DigitizerScratch::Pad& p = scratch->pads[index];
      const int i = index % nx, j = (index / nx) % ny, k = index / (nx * ny);
      if (!IsDead(i, j, k)) {
        Hit h;
        h.i = static_cast<uint8_t>(i);
        h.j = static_cast<uint8_t>(j);
        h.k = static_cast<uint8_t>(k);
        if (p.charge >= t1) {
          h.threshold = p.charge >= t3 ? 3 : (p.charge >= t2 ? 2 : 1);
          h.segment = p.best_seg;
          hits->push_back(h);
        } else if (p.noise) {
          h.threshold = 1;
          h.segment = -1;
          hits->push_back(h);
        }
      }
      p = DigitizerScratch::Pad{};
    }
  }
}

}  // namespace sdhcal::sim
