#include "fit/polynomial_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdhcal::fit {

std::vector<ProfilePoint> Profile(std::span<const double> x, std::span<const double> y, int bins,
                                  double lo, double hi) {
  if (x.size() != y.size()) throw std::invalid_argument("Profile: x and y differ in length");
  if (bins < 1 || !(hi > lo)) throw std::invalid_argument("Profile: needs bins >= 1 and hi > lo");
  std::vector<double> sum(bins, 0.0), sum2(bins, 0.0);
  std::vector<int> n(bins, 0);
  const double width = (hi - lo) / bins;
  for (size_t e = 0; e < x.size(); ++e) {
    if (!(x[e] >= lo && x[e] <= hi) || !std::isfinite(y[e])) continue;
    const int b = std::min(bins - 1, static_cast<int>((x[e] - lo) / width));
    sum[b] += y[e];
    sum2[b] += y[e] * y[e];
    ++n[b];
  }
  std::vector<ProfilePoint> out(bins);
  for (int b = 0; b < bins; ++b) {
    ProfilePoint& p = out[b];
    p.x = lo + (b + 0.5) * width;
    p.entries = n[b];
    if (n[b] == 0) continue;
    p.y = sum[b] / n[b];
    if (n[b] >= 2) {
      // The sample variance (n − 1): the error of the mean of a few entries is not understated.
      const double var = std::max(0.0, (sum2[b] - n[b] * p.y * p.y) / (n[b] - 1));
      p.error = std::sqrt(var / n[b]);
    }
  }
  return out;
}

double PolynomialFit::Eval(double x) const {
  double v = 0;
  for (size_t k = coefficients.size(); k-- > 0;) v = v * x + coefficients[k];
  return v;
}

double PolynomialFit::EvalError(double x) const {
  const size_t m = coefficients.size();
  double var = 0;
  for (size_t a = 0; a < m; ++a) {
    for (size_t b = 0; b < m; ++b) {
      var += std::pow(x, static_cast<double>(a)) * covariance[a * m + b] *
             std::pow(x, static_cast<double>(b));
    }
  }
  return std::sqrt(std::max(0.0, var));
}

PolynomialFit FitPolynomial(std::span<const ProfilePoint> points, int degree) {
  if (degree < 0 || degree > 6) throw std::invalid_argument("FitPolynomial: degree must be in 0 … 6");
  PolynomialFit fit;
  std::vector<const ProfilePoint*> used;
  for (const ProfilePoint& p : points) {
    if (p.error > 0 && std::isfinite(p.y) && std::isfinite(p.x)) used.push_back(&p);
  }
  const int m = degree + 1;
  const int n = static_cast<int>(used.size());
  fit.ndf = n - m;
  if (n < m) return fit;
  // x is mapped to u = (x − centre) / half so that the powers stay of order 1; the
  // coefficients are then turned back into powers of x.
  double lo = used.front()->x, hi = lo;
  for (const ProfilePoint* p : used) {
    lo = std::min(lo, p->x);
    hi = std::max(hi, p->x);
  }
  const double centre = 0.5 * (lo + hi);
  const double half = hi > lo ? 0.5 * (hi - lo) : 1.0;
  Eigen::MatrixXd a(n, m);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const double u = (used[i]->x - centre) / half, w = 1.0 / used[i]->error;
    double power = 1;
    for (int k = 0; k < m; ++k, power *= u) a(i, k) = power * w;
    b(i) = used[i]->y * w;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < m) return fit;
  const Eigen::VectorXd cu = qr.solve(b);
  const Eigen::MatrixXd cov_u = (a.transpose() * a).inverse();
  fit.chi2 = (a * cu - b).squaredNorm();
  // f(x) = Σ_k cu_k ((x − centre)/half)^k = Σ_j c_j x^j: c = T cu with
  // T(j, k) = C(k, j) (−centre)^(k−j) / half^k.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k < m; ++k) {
    double binom = 1;  // C(k, j), built up over j
    for (int j = 0; j <= k; ++j) {
      if (j > 0) binom = binom * (k - j + 1) / j;
      t(j, k) = binom * std::pow(-centre, k - j) / std::pow(half, k);
    }
  }
  const Eigen::VectorXd c = t * cu;
  const Eigen::MatrixXd cov = t * cov_u * t.transpose();
  fit.coefficients.assign(c.data(), c.data() + m);
  fit.covariance.resize(static_cast<size_t>(m) * m);
  for (int r = 0; r < m; ++r) {
    for (int q = 0; q < m; ++q) fit.covariance[static_cast<size_t>(r) * m + q] = cov(r, q);
  }
  fit.ok = std::all_of(fit.coefficients.begin(), fit.coefficients.end(),
                       [](double v) { return std::isfinite(v); });
  return fit;
}

}  // namespace sdhcal::fit
