// A numeric CSV file as the tests read it: the header's column names and
// the rows as numbers (the files a run writes: frames, probes, contacts).
#pragma once
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "tests/child_process.hpp"

namespace tinydem_test {

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    REQUIRE(it != columns.end());
    return static_cast<std::size_t>(it - columns.begin());
  }
  std::vector<double> column(const std::string& name) const {
    const std::size_t c = col(name);
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r.at(c));
    return out;
  }
};

inline Csv read_csv(const std::string& path) {
  Csv c;
  std::istringstream in(slurp(path));
  std::string line;
  REQUIRE(std::getline(in, line));
  std::istringstream h(line);
  for (std::string f; std::getline(h, f, ',');) c.columns.push_back(f);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream r(line);
    for (std::string f; std::getline(r, f, ',');) row.push_back(std::stod(f));
    c.rows.push_back(row);
  }
  return c;
}

}  // namespace tinydem_test
