// Tables of a study (one CSV file each) and the power-law fit that gives an
// observed order of convergence.
#pragma once
#include <string>
#include <vector>

namespace tinydem::study {

struct Table {
  std::string name;                  // file name without ".csv"
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  void add(std::vector<std::string> row) { rows.push_back(std::move(row)); }
  // Writes DIR/<name>.csv atomically; returns its path.
  std::string write(const std::string& dir) const;
};

// A number as a CSV field: %.6g, "nan" / "inf" spelled out.
std::string num(double x);
std::string yes_no(bool b);

// Least-squares slope p of log(err) = p log(x) + c over the points with
// x <= x_max and floor < err (err below floor is round-off), finite only.
// Returns NaN when fewer than 3 points qualify.
struct OrderFit {
  double order = 0;
  int points = 0;
};
OrderFit fit_order(const std::vector<double>& x, const std::vector<double>& err, double x_max, double floor = 1e-11);

}  // namespace tinydem::study
