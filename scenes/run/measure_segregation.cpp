// type = "segregation": radial segregation in a rotating drum. At every
// frame, in the plane normal to the drum's axis, the mean distance of each
// of the two species (the smallest and the largest beads) from the bed's
// centre of mass, over the mean distance of all particles, and their
// difference, the segregation index (measure_segregation.hpp gives the
// definitions and the spread of the index over random labellings).
//
// In a rolling drum the bed turns about a point near its centre of mass;
// small beads fall through the gaps of the flowing layer and are carried
// into the core of that circulation, the large ones ride out to the
// periphery: the index grows from about 0 (a mixture) towards its largest
// value, reached when the small beads fill a core disc and the large ones
// the ring around it.
#include "scenes/run/measure_segregation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace tinydem {

SegregationFigures segregation_figures(const std::vector<Vec3>& x, const std::vector<double>& R,
                                       const std::vector<std::uint32_t>& species, const Vec3& axis) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SegregationFigures f;
  f.particles = x.size();
  f.small = f.large = f.index = f.random_sd = nan;
  if (x.empty()) return f;
  const Vec3 a = (1.0 / norm(axis)) * axis;
  auto across = [&](const Vec3& p) { return p - dot(p, a) * a; };

  Vec3 centre;
  double weight = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = R[i] * R[i] * R[i];
    centre = centre + w * across(x[i]);
    weight += w;
  }
  centre = (1.0 / weight) * centre;
  f.centre = centre;

  std::vector<double> d(x.size());
  double d_all = 0;
  struct Sums {
    double n = 0, R = 0, d = 0;
  };
  std::map<std::uint32_t, Sums> by_species;  // in species order
  for (std::size_t i = 0; i < x.size(); ++i) {
    d[i] = norm(across(x[i]) - centre);
    d_all += d[i];
    Sums& s = by_species[species[i]];
    s.n += 1, s.R += R[i], s.d += d[i];
  }
  d_all /= double(x.size());
  if (by_species.size() < 2 || !(d_all > 0)) return f;

  // Smallest and largest mean radius; on a tie the lower species number is
  // the small one (the map is in species order and the comparisons strict).
  auto small = by_species.begin(), large = by_species.begin();
  for (auto it = by_species.begin(); it != by_species.end(); ++it) {
    const double r = it->second.R / it->second.n;
    if (r < small->second.R / small->second.n) small = it;
    if (r > large->second.R / large->second.n) large = it;
  }
  if (small == large) large = std::next(by_species.begin());  // every mean radius equal
  f.small_species = small->first, f.large_species = large->first;
  const double ns = small->second.n, nl = large->second.n;
  f.small = small->second.d / ns / d_all;
  f.large = large->second.d / nl / d_all;
  f.index = f.large - f.small;

  // The spread of the index when the labels of these two species are dealt
  // at random to the same positions.
  const double n = ns + nl;
  const double mean = (small->second.d + large->second.d) / n;
  double var = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (species[i] == f.small_species || species[i] == f.large_species) var += (d[i] - mean) * (d[i] - mean);
  var /= n;
  f.random_sd = n > 1 ? std::sqrt(var * n / (n - 1) * (1 / ns + 1 / nl)) / d_all : nan;
  return f;
}

namespace {

class SegregationProbe : public Probe {
 public:
  explicit SegregationProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "particles,small,large,index,random_sd,centre_x,centre_y,centre_z"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const Particles& p = sim.world().particles();
    std::vector<Vec3> x(p.size());
    std::vector<double> R(p.size());
    std::vector<std::uint32_t> species(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      x[i] = p.x[i];
      R[i] = p.R[i];
      species[i] = sim.species(p.id[i]);
    }
    const SegregationFigures f = segregation_figures(x, R, species, spec_.axis);
    return {{double(f.particles), f.small, f.large, f.index, f.random_sd, f.centre.x, f.centre.y, f.centre.z}};
  }

  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation& sim) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Row: step, time, particles, small, large, index, random_sd, centre x y z.
    const std::vector<double> none(10, nan);
    const std::vector<double>* start = &none;
    const double at = spec_.start - 0.5 * sim.world().dt();  // a sample's time is a sum of steps: round-off
    for (const std::vector<double>& r : rows)
      if (r[1] >= at && std::isfinite(r[5])) {
        start = &r;
        break;
      }
    const std::vector<double>& end = rows.empty() ? none : rows.back();
    return {{"", "start_time", (*start)[1], "s"},
            {"", "small_start", (*start)[3], "1"},
            {"", "large_start", (*start)[4], "1"},
            {"", "index_start", (*start)[5], "1"},
            {"", "small_end", end[3], "1"},
            {"", "large_end", end[4], "1"},
            {"", "index_end", end[5], "1"},
            {"", "random_sd_end", end[6], "1"}};
  }

 private:
  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_segregation_probe(const MeasureSpec& spec) { return std::make_unique<SegregationProbe>(spec); }

}  // namespace tinydem
