#include "study_table.hpp"

#include <cmath>
#include <limits>

#include "atomic_file.hpp"

namespace tinydem::study {

std::string Table::write(const std::string& dir) const {
  const std::string path = dir + "/" + name + ".csv";
  write_file_atomically(path, [&](std::FILE* f) {
    for (std::size_t c = 0; c < columns.size(); ++c) put(f, "%s%s", c ? "," : "", columns[c].c_str());
    put(f, "\n");
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < row.size(); ++c) put(f, "%s%s", c ? "," : "", row[c].c_str());
      put(f, "\n");
    }
  });
  return path;
}

std::string num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

OrderFit fit_order(const std::vector<double>& x, const std::vector<double>& err, double x_max, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < x.size() && k < err.size(); ++k) {
    if (!(x[k] > 0 && x[k] <= x_max && err[k] > floor && std::isfinite(err[k]))) continue;
    const double lx = std::log(x[k]), ly = std::log(err[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  OrderFit fit;
  fit.points = n;
  const double det = n * sxx - sx * sx;
  fit.order = n >= 3 && det > 0 ? (n * sxy - sx * sy) / det : std::numeric_limits<double>::quiet_NaN();
  return fit;
}

}  // namespace tinydem::study
