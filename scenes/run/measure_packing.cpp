// type = "packing": the packing fraction and the mean coordination number of
// the particles whose centres lie inside a box `region`, at every frame.
//
// Packing fraction: the volume 4/3 pi R^3 of every particle whose centre is
// inside the box, summed, over the box's volume (whole spheres: a particle
// that sticks out of the box counts fully, one whose centre is outside not
// at all, so the estimate is unbiased for a box several diameters wide).
// Coordination number: the contacts with other particles (delta > 0, as
// World::contacts reports them; mesh contacts are not counted) of the
// particles inside the box, averaged over those particles. A pair with both
// particles inside counts once for each. The course's exercise 13
// (docs/course/13-*.md) builds this measure step by step.
#include <cmath>
#include <limits>
#include <unordered_set>

#include "scenes/run/measure.hpp"

namespace tinydem {

namespace {

class PackingProbe : public Probe {
 public:
  explicit PackingProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "particles,packing,coordination"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const Box& box = *spec_.region;
    const Particles& p = sim.world().particles();
    std::unordered_set<std::uint32_t> inside;  // stable ids of the particles inside
    double volume = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (box.contains(p.x[i])) {
        inside.insert(p.id[i]);
        volume += 4.0 / 3.0 * M_PI * p.R[i] * p.R[i] * p.R[i];
      }
    double ends = 0;  // contact ends on particles inside
    for (const ContactReport& c : sim.world().contacts()) {
      if (c.id_j < 0) continue;  // the mesh
      ends += double(inside.count(c.id_i)) + double(inside.count(std::uint32_t(c.id_j)));
    }
    const double n = double(inside.size());
    const double box_volume = (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y) * (box.hi.z - box.lo.z);
    return {{n, volume / box_volume, n > 0 ? ends / n : std::numeric_limits<double>::quiet_NaN()}};
  }

  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation&) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (rows.empty()) return {{"", "packing", nan, "1"}, {"", "coordination", nan, "contacts"}, {"", "particles", 0, "particles"}};
    const std::vector<double>& last = rows.back();  // step, time, particles, packing, coordination
    return {{"", "packing", last[3], "1"}, {"", "coordination", last[4], "contacts"}, {"", "particles", last[2], "particles"}};
  }

 private:
  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_packing_probe(const MeasureSpec& spec) { return std::make_unique<PackingProbe>(spec); }

}  // namespace tinydem
