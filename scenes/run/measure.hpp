// Measures of a run ([[measure]] in a scene file): each samples the world at
// every frame (and every `interval`, where it has one) into DIR/<name>.csv,
// rewritten at every frame, and at the end of the run sums up in
// DIR/summary.csv (measure,quantity,value,unit). Every file is written
// atomically; a resumed run keeps the rows of the frames before it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenes/run/least_squares.hpp"
#include "scenes/run/simulation.hpp"

namespace tinydem {

struct SummaryRow {
  std::string measure, quantity;
  double value = 0;
  std::string unit;
};

// One kind of measure (measure_flow.cpp, measure_repose.cpp, measure_rolling.cpp,
// measure_series.cpp for [[probe]]).
class Probe {
 public:
  virtual ~Probe() = default;
  // The CSV header after "step,time".
  virtual std::string columns() const = 0;
  // The values after "step,time" of each row a sample adds.
  virtual std::vector<std::vector<double>> sample(const Simulation& sim) const = 0;
  // From all rows (each starting with step and time) and the final state.
  virtual std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation& sim) const = 0;
};

std::unique_ptr<Probe> make_probe(const MeasureSpec& spec);

std::unique_ptr<Probe> make_flow_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_repose_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_rolling_probe(const MeasureSpec& spec);
std::unique_ptr<Probe> make_series_probe(const MeasureSpec& spec);  // [[probe]]

class Measurements {
 public:
  // Without resume, removes the files an earlier run's measures left in dir.
  // An empty dir keeps the rows in memory and writes no file (the study).
  Measurements(std::string dir, const Simulation& sim, bool resume);
  // Takes the rows up to step (the last complete frame's) from the files the
  // interrupted run wrote.
  void resume(std::int64_t step);
  // The first step after `step` at which some measure samples between frames
  // (INT64_MAX when none does).
  std::int64_t next_sample(std::int64_t step) const;
  // Samples the measures due now: all of them at a frame (and then rewrites
  // their files), else those whose interval divides the step.
  void sample(const Simulation& sim, bool frame);
  // Writes DIR/summary.csv (unless in memory) and returns its rows.
  std::vector<SummaryRow> finish(const Simulation& sim);
  bool empty() const { return measures_.empty(); }

 private:
  struct Entry {
    MeasureSpec spec;
    std::unique_ptr<Probe> probe;
    std::vector<std::vector<double>> rows;
    std::int64_t interval = 0;  // steps; 0 = frames only
  };
  void write(const Entry& e) const;
  std::string dir_;
  std::vector<Entry> measures_;
};

}  // namespace tinydem
