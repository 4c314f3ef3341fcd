#include "scenes/run/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <sstream>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

std::unique_ptr<Probe> make_packing_probe(const MeasureSpec& spec);  // measure_packing.cpp
std::unique_ptr<Probe> make_bagnold_probe(const MeasureSpec& spec);  // measure_bagnold.cpp
std::unique_ptr<Probe> make_segregation_probe(const MeasureSpec& spec);  // measure_segregation.cpp

std::unique_ptr<Probe> make_probe(const MeasureSpec& spec) {
  switch (spec.type) {
    case MeasureType::Flow: return make_flow_probe(spec);
    case MeasureType::Repose: return make_repose_probe(spec);
    case MeasureType::Rolling: return make_rolling_probe(spec);
    case MeasureType::Series: return make_series_probe(spec);
    case MeasureType::Packing: return make_packing_probe(spec);
    case MeasureType::Bagnold: return make_bagnold_probe(spec);
    case MeasureType::Segregation: return make_segregation_probe(spec);
  }
  return nullptr;
}

Measurements::Measurements(std::string dir, const Simulation& sim, bool resume) : dir_(std::move(dir)) {
  const double dt = sim.world().dt();
  for (const MeasureSpec& m : sim.scene().measures)
    measures_.push_back({m, make_probe(m), {}, m.interval > 0 ? std::max<std::int64_t>(1, std::llround(m.interval / dt)) : 0});
  if (resume || dir_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(dir_ + "/summary.csv", ec);
  for (const Entry& e : measures_) std::filesystem::remove(dir_ + "/" + e.spec.name + ".csv", ec);
}

void Measurements::resume(std::int64_t step) {
  for (Entry& e : measures_) {
    const std::string path = dir_ + "/" + e.spec.name + ".csv";
    std::string text;
    try {
      text = read_file(path);
    } catch (const std::exception& ex) {
      throw InputError(std::string(ex.what()) + " (needed to resume)");
    }
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    e.rows.clear();
    while (std::getline(in, line)) {
      std::vector<double> row;
      const char* p = line.c_str();
      for (char* end = nullptr;; p = end + 1) {
        row.push_back(std::strtod(p, &end));
        if (*end != ',') break;
      }
      if (row[0] > double(step)) break;
      e.rows.push_back(std::move(row));
    }
    // A measure samples every frame; a probe only at its interval.
    if (e.spec.at_frames && (e.rows.empty() || e.rows.back()[0] != double(step)))
      throw InputError(path + ": has no rows of step " + std::to_string(step) + " (needed to resume)");
  }
}

void Measurements::write(const Entry& e) const {
  write_file_atomically(dir_ + "/" + e.spec.name + ".csv", [&](std::FILE* f) {
    put(f, "step,time,%s\n", e.probe->columns().c_str());
    for (const std::vector<double>& row : e.rows) {
      for (std::size_t k = 0; k < row.size(); ++k) put(f, k ? ",%.17g" : "%.17g", row[k]);
      put(f, "\n");
    }
  });
}

std::int64_t Measurements::next_sample(std::int64_t step) const {
  std::int64_t next = INT64_MAX;
  for (const Entry& e : measures_)
    if (e.interval > 0) next = std::min(next, (step / e.interval + 1) * e.interval);
  return next;
}

void Measurements::sample(const Simulation& sim, bool frame) {
  const std::int64_t step = sim.world().step_count();
  for (Entry& e : measures_) {
    const bool due = (frame && e.spec.at_frames) || (e.interval > 0 && step % e.interval == 0);
    if (due && (e.rows.empty() || e.rows.back()[0] != double(step)))
      for (std::vector<double>& values : e.probe->sample(sim)) {
        values.insert(values.begin(), {double(step), sim.world().time()});
        e.rows.push_back(std::move(values));
      }
    if (frame && !dir_.empty()) write(e);
  }
}

std::vector<SummaryRow> Measurements::finish(const Simulation& sim) {
  std::vector<SummaryRow> all;
  for (const Entry& e : measures_)
    for (SummaryRow& row : e.probe->summarize(e.rows, sim)) {
      row.measure = e.spec.name;
      all.push_back(std::move(row));
    }
  if (measures_.empty() || dir_.empty()) return all;
  write_file_atomically(dir_ + "/summary.csv", [&](std::FILE* f) {
    put(f, "measure,quantity,value,unit\n");
    for (const SummaryRow& r : all)
      put(f, "%s,%s,%.17g,%s\n", r.measure.c_str(), r.quantity.c_str(), r.value, r.unit.c_str());
  });
  return all;
}

}  // namespace tinydem
