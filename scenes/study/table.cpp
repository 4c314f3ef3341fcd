#include "scenes/study/table.hpp"

#include <cmath>
#include <limits>

#include "scenes/files/atomic_file.hpp"
#include "scenes/run/least_squares.hpp"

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
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < x.size() && k < err.size(); ++k) {
    if (!(x[k] > 0 && x[k] <= x_max && err[k] > floor && std::isfinite(err[k]))) continue;
    lx.push_back(std::log(x[k]));
    ly.push_back(std::log(err[k]));
  }
  OrderFit fit;
  fit.points = int(lx.size());
  fit.order = fit.points >= 3 ? least_squares_slope(lx, ly) : std::numeric_limits<double>::quiet_NaN();
  return fit;
}

}  // namespace tinydem::study
