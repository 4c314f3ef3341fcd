#include "scenes/study/beverloo.hpp"

#include <cmath>
#include <limits>

#include "scenes/run/least_squares.hpp"

namespace tinydem::study {

double beverloo_rate(double C, double rho_b, double g, double D, double d, double k) {
  return C * rho_b * std::sqrt(g) * std::pow(D - k * d, 2.5);
}

BeverlooFit fit_beverloo(const std::vector<double>& D, const std::vector<double>& W, double rho_b, double g, double d,
                         double k) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x, y;  // log(D - k d), log(W)
  double sum_logC = 0;
  for (std::size_t i = 0; i < D.size() && i < W.size(); ++i) {
    const double gap = D[i] - k * d;
    if (!(gap > 0) || !(W[i] > 0) || !std::isfinite(W[i])) continue;
    x.push_back(std::log(gap));
    y.push_back(std::log(W[i]));
    sum_logC += y.back() - std::log(rho_b * std::sqrt(g)) - 2.5 * x.back();
  }
  BeverlooFit f;
  const int n = int(x.size());
  f.points = n;
  f.C = n >= 1 ? std::exp(sum_logC / n) : nan;
  f.exponent = least_squares_slope(x, y);
  double sx = 0, sy = 0;
  for (int i = 0; i < n; ++i) sx += x[i], sy += y[i];
  f.prefactor = std::isfinite(f.exponent) ? std::exp((sy - f.exponent * sx) / n) : nan;
  return f;
}

}  // namespace tinydem::study
