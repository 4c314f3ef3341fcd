#include "measure.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "atomic_file.hpp"
#include "input_error.hpp"

namespace tinydem {

std::unique_ptr<Probe> make_probe(const MeasureSpec& spec) {
  switch (spec.type) {
    case MeasureType::Flow: return make_flow_probe(spec);
    case MeasureType::Repose: return make_repose_probe(spec);
    case MeasureType::Rolling: return make_rolling_probe(spec);
  }
  return nullptr;
}

Measurements::Measurements(std::string dir, const Scene& scene, bool resume) : dir_(std::move(dir)) {
  for (const MeasureSpec& m : scene.measures) measures_.push_back({m, make_probe(m), {}});
  if (resume) return;
  std::error_code ec;
  std::filesystem::remove(dir_ + "/summary.csv", ec);
  for (const Entry& e : measures_) std::filesystem::remove(dir_ + "/" + e.spec.name + ".csv", ec);
}

void Measurements::resume(int frame) {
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
      if (row[0] > frame) break;
      e.rows.push_back(std::move(row));
    }
    if (e.rows.empty() || e.rows.back()[0] != frame)
      throw InputError(path + ": has no rows of frame " + std::to_string(frame) + " (needed to resume)");
  }
}

void Measurements::write(const Entry& e) const {
  write_file_atomically(dir_ + "/" + e.spec.name + ".csv", [&](std::FILE* f) {
    put(f, "frame,time,%s\n", e.probe->columns().c_str());
    for (const std::vector<double>& row : e.rows) {
      for (std::size_t k = 0; k < row.size(); ++k) put(f, k ? ",%.17g" : "%.17g", row[k]);
      put(f, "\n");
    }
  });
}

void Measurements::sample(int frame, const Simulation& sim) {
  for (Entry& e : measures_) {
    for (std::vector<double>& values : e.probe->sample(sim)) {
      values.insert(values.begin(), {double(frame), sim.world().time()});
      e.rows.push_back(std::move(values));
    }
    write(e);
  }
}

std::vector<SummaryRow> Measurements::finish(const Simulation& sim) {
  std::vector<SummaryRow> all;
  for (const Entry& e : measures_)
    for (SummaryRow& row : e.probe->summarize(e.rows, sim)) {
      row.measure = e.spec.name;
      all.push_back(std::move(row));
    }
  if (measures_.empty()) return all;
  write_file_atomically(dir_ + "/summary.csv", [&](std::FILE* f) {
    put(f, "measure,quantity,value,unit\n");
    for (const SummaryRow& r : all)
      put(f, "%s,%s,%.17g,%s\n", r.measure.c_str(), r.quantity.c_str(), r.value, r.unit.c_str());
  });
  return all;
}

}  // namespace tinydem
