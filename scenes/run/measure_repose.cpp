// type = "repose": the angle of repose of a heap about a vertical axis.
//
// The heap's surface is its upper envelope: particle tops (z + R) binned by
// distance r from the axis (bins two mean radii wide) and by eight sectors
// around it; a bin's height is the highest top in it, averaged over the
// sectors that have particles there. A straight line fitted to height
// against r on the flank, between 20% and 80% of the heap's height above the
// base (the rounded cap and the toe left out), has slope -tan(angle).
#include <algorithm>
#include <cmath>
#include <limits>

#include "scenes/run/measure.hpp"

namespace tinydem {

namespace {

constexpr int kSectors = 8;

struct Heap {
  double angle = std::numeric_limits<double>::quiet_NaN();  // degrees
  double height = 0, radius = 0;                            // m above the base, m from the axis
  double particles = 0;
};

Heap measure_heap(const Particles& p, const MeasureSpec& spec) {
  Heap h;
  double r_mean = 0, r_max = 0, top = spec.base;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i].z < spec.base) continue;  // fallen off the plate
    const double r = std::hypot(p.x[i].x - spec.axis.x, p.x[i].y - spec.axis.y);
    r_mean += p.R[i];
    r_max = std::max(r_max, r);
    top = std::max(top, p.x[i].z + p.R[i]);
    h.particles += 1;
  }
  if (h.particles < 10) return h;
  r_mean /= h.particles;
  h.height = top - spec.base;
  h.radius = r_max;
  const double width = 2 * r_mean;
  const int bins = int(r_max / width) + 1;
  std::vector<double> highest(std::size_t(bins) * kSectors, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i].z < spec.base) continue;
    const double dx = p.x[i].x - spec.axis.x, dy = p.x[i].y - spec.axis.y;
    const int b = std::min(bins - 1, int(std::hypot(dx, dy) / width));
    const int s = std::min(kSectors - 1, int((std::atan2(dy, dx) + M_PI) / (2 * M_PI) * kSectors));
    double& cell = highest[std::size_t(b) * kSectors + s];
    cell = std::max(cell, p.x[i].z + p.R[i]);
  }
  std::vector<double> r, z;
  for (int b = 0; b < bins; ++b) {
    double sum = 0;
    int n = 0;
    for (int s = 0; s < kSectors; ++s) {
      const double c = highest[std::size_t(b) * kSectors + s];
      if (std::isfinite(c)) {
        sum += c;
        ++n;
      }
    }
    if (!n) continue;
    const double above = sum / n - spec.base;
    if (above >= 0.2 * h.height && above <= 0.8 * h.height) {
      r.push_back((b + 0.5) * width);
      z.push_back(above);
    }
  }
  if (r.size() < 3) return h;
  const double slope = least_squares_slope(r, z);
  h.angle = std::atan(-slope) * 180 / M_PI;
  return h;
}

class ReposeProbe : public Probe {
 public:
  explicit ReposeProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "angle,height,radius,particles"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const Heap h = measure_heap(sim.world().particles(), spec_);
    return {{h.angle, h.height, h.radius, h.particles}};
  }

  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation&) const override {
    const std::vector<double> last = rows.empty() ? std::vector<double>(6, 0.0) : rows.back();
    return {{"", "angle", last[2], "degrees"},
            {"", "height", last[3], "m"},
            {"", "radius", last[4], "m"},
            {"", "particles", last[5], "particles"}};
  }

 private:
  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_repose_probe(const MeasureSpec& spec) { return std::make_unique<ReposeProbe>(spec); }

}  // namespace tinydem
