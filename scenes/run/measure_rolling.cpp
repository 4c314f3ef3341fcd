// type = "rolling": each particle's speed v and spin |omega| R; rolling
// without slipping on a surface gives |omega| R / v = 1. Also each
// particle's travel time: from its first sample to the first sample with
// its centre below `finish`.
#include <cmath>
#include <limits>
#include <map>

#include "scenes/run/measure.hpp"

namespace tinydem {

namespace {

class RollingProbe : public Probe {
 public:
  explicit RollingProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "id,x,y,z,speed,omega_R,ratio,counted"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const ParticleTable rows = sim.table();  // in id order
    std::vector<std::vector<double>> out;
    for (const ParticleRow& p : rows) {
      const double id = double(p.id);  // stable when particles have left
      const double v = norm(p.v), wR = norm(p.w) * p.R;
      const double ratio = v > 0 ? wR / v : std::numeric_limits<double>::quiet_NaN();
      const bool inside = !spec_.region || (p.x.x >= spec_.region->lo.x && p.x.x <= spec_.region->hi.x &&
                                            p.x.y >= spec_.region->lo.y && p.x.y <= spec_.region->hi.y &&
                                            p.x.z >= spec_.region->lo.z && p.x.z <= spec_.region->hi.z);
      const bool counted = inside && v >= spec_.min_speed;
      out.push_back({id, p.x.x, p.x.y, p.x.z, v, wR, ratio, counted ? 1.0 : 0.0});
    }
    return out;
  }

  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation&) const override {
    double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int samples = 0;
    std::map<int, double> start, arrival;  // id -> time
    for (const std::vector<double>& r : rows) {
      const int id = int(r[2]);
      if (r[9] > 0) {
        sum += r[8];
        lo = std::min(lo, r[8]);
        hi = std::max(hi, r[8]);
        ++samples;
      }
      if (!start.count(id)) start[id] = r[1];
      if (r[5] < spec_.finish && !arrival.count(id)) arrival[id] = r[1] - start[id];
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<SummaryRow> out{{"", "spin_ratio_mean", samples ? sum / samples : nan, "1"},
                                {"", "spin_ratio_min", samples ? lo : nan, "1"},
                                {"", "spin_ratio_max", samples ? hi : nan, "1"},
                                {"", "spin_ratio_samples", double(samples), "samples"},
                                {"", "arrived", double(arrival.size()), "particles"}};
    for (const auto& [id, t] : arrival) out.push_back({"", "travel_time_" + std::to_string(id), t, "s"});
    return out;
  }

 private:
  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_rolling_probe(const MeasureSpec& spec) { return std::make_unique<RollingProbe>(spec); }

}  // namespace tinydem
