// type = "flow": how many particles (and how much mass) have passed below a
// height, and the discharge rate while it is steady.
#include <cmath>
#include <limits>

#include "scenes/run/measure.hpp"

namespace tinydem {

namespace {

class FlowProbe : public Probe {
 public:
  explicit FlowProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "count,mass"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const Particles& p = sim.world().particles();
    double count = 0, mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z < spec_.below) {
        count += 1;
        mass += p.mass(i);
      }
    return {{count, mass}};
  }

  // The rate is fitted while the passed mass grows from 20% to 80% of its
  // largest value (the first discharge, if a flip starts another), and
  // separately over each half of that window: equal halves mean a steady flow.
  // A quantity that is undefined has no row: first_passage when nothing has
  // passed, a rate whose window holds fewer than two samples (nothing passed,
  // or the mass jumped across the window between two samples: sample more
  // often, with more frames or the measure's interval).
  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation&) const override {
    double first = std::numeric_limits<double>::quiet_NaN(), peak = 0, peak_count = 0;
    std::size_t peak_row = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k][2] > 0 && std::isnan(first)) first = rows[k][1];
      if (rows[k][3] > peak) {
        peak = rows[k][3];
        peak_count = rows[k][2];
        peak_row = k;
      }
    }
    auto fit = [&](double lo, double hi) {
      std::vector<double> t, m;
      for (std::size_t k = 0; k <= peak_row && k < rows.size(); ++k)
        if (rows[k][3] >= lo * peak && rows[k][3] <= hi * peak) {
          t.push_back(rows[k][1]);
          m.push_back(rows[k][3]);
        }
      return peak > 0 ? least_squares_slope(t, m) : std::numeric_limits<double>::quiet_NaN();
    };
    std::vector<SummaryRow> out = {{"", "passed", peak_count, "particles"}, {"", "passed_mass", peak, "kg"}};
    auto add = [&](const char* quantity, double value, const char* unit) {
      if (std::isfinite(value)) out.push_back({"", quantity, value, unit});
    };
    add("first_passage", first, "s");
    add("rate", fit(0.2, 0.8), "kg/s");
    add("rate_early", fit(0.2, 0.5), "kg/s");
    add("rate_late", fit(0.5, 0.8), "kg/s");
    return out;
  }

 private:
  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_flow_probe(const MeasureSpec& spec) { return std::make_unique<FlowProbe>(spec); }

}  // namespace tinydem
