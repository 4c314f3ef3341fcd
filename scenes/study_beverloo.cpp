#include "study_beverloo.hpp"

#include <cmath>
#include <limits>

namespace tinydem::study {

double beverloo_rate(double C, double rho_b, double g, double D, double d, double k) {
  return C * rho_b * std::sqrt(g) * std::pow(D - k * d, 2.5);
}

BeverlooFit fit_beverloo(const std::vector<double>& D, const std::vector<double>& W, double rho_b, double g, double d,
                         double k) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double sum_logC = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < D.size() && i < W.size(); ++i) {
    const double gap = D[i] - k * d;
    if (!(gap > 0) || !(W[i] > 0) || !std::isfinite(W[i])) continue;
    const double x = std::log(gap), y = std::log(W[i]);
    sum_logC += y - std::log(rho_b * std::sqrt(g)) - 2.5 * x;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  BeverlooFit f;
  f.points = n;
  f.C = n >= 1 ? std::exp(sum_logC / n) : nan;
  const double det = n * sxx - sx * sx;
  f.exponent = n >= 2 && det > 0 ? (n * sxy - sx * sy) / det : nan;
  f.prefactor = n >= 2 && det > 0 ? std::exp((sy - f.exponent * sx) / n) : nan;
  return f;
}

}  // namespace tinydem::study
