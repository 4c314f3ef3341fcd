// Measures of a run ([[measure]] in a scene file): each samples the world at
// every frame into DIR/<name>.csv, and at the end of the run sums up in
// DIR/summary.csv (measure,quantity,value,unit). Every file is written
// atomically; a resumed run keeps the rows of the frames before it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "simulation.hpp"

namespace tinydem {

struct SummaryRow {
  std::string measure, quantity;
  double value = 0;
  std::string unit;
};

// One kind of measure (measure_flow.cpp, measure_repose.cpp, measure_rolling.cpp).
class Probe {
 public:
  virtual ~Probe() = default;
  // The CSV header after "frame,time".
  virtual std::string columns() const = 0;
  // The values after "frame,time" of each row this frame adds.
  virtual std::vector<std::vector<double>> sample(const Simulation& sim) const = 0;
  // From all rows (each starting with frame and time) and the final state.
  virtual std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation& sim) const = 0;
};

std::unique_ptr<Probe> make_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_flow_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_repose_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_rolling_probe(const MeasureSpec& spec);

class Measurements {
 public:
  // Without resume, removes the files an earlier run's measures left in dir.
  Measurements(std::string dir, const Scene& scene, bool resume);
  // Takes the rows of frames 0..frame from the files the interrupted run wrote.
  void resume(int frame);
  void sample(int frame, const Simulation& sim);
  // Writes DIR/summary.csv and returns its rows.
  std::vector<SummaryRow> finish(const Simulation& sim);
  bool empty() const { return measures_.empty(); }

 private:
  struct Entry {
    MeasureSpec spec;
    std::unique_ptr<Probe> probe;
    std::vector<std::vector<double>> rows;
  };
  void write(const Entry& e) const;
  std::string dir_;
  std::vector<Entry> measures_;
};

}  // namespace tinydem
