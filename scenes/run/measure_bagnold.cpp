// type = "bagnold": the flow down a rough incline (a periodic chute). Each
// sample bins the particles by height above `base` into layers and records
// each layer's mean downslope velocity and count, with the mean downslope
// speed and the kinetic energy of all particles. The summary says whether
// the flow is steady (the mean speed and the kinetic energy over the two
// halves of the averaging window) and fits the time-averaged velocity
// profile with Bagnold's, u(z) = u_0 + c (h^(3/2) - (h - z)^(3/2)) (Bagnold
// 1954; Silbert et al., Phys. Rev. E 64, 051302, 2001), h the flow's depth.
// The downslope direction is that of gravity's component along the base (x, y).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "scenes/run/measure.hpp"

namespace tinydem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LineFit {
  double a = kNaN, c = kNaN, r2 = kNaN;  // y = a + c x, and its coefficient of determination
};

// Weighted least squares of y = a + c x.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w) {
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sw += w[k], sx += w[k] * x[k], sy += w[k] * y[k];
  LineFit f;
  if (x.size() < 3 || sw <= 0) return f;
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += w[k] * (x[k] - mx) * (x[k] - mx);
    sxy += w[k] * (x[k] - mx) * (y[k] - my);
    syy += w[k] * (y[k] - my) * (y[k] - my);
  }
  if (sxx <= 0 || syy <= 0) return f;
  f.c = sxy / sxx;
  f.a = my - f.c * mx;
  double res = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double e = y[k] - f.a - f.c * x[k];
    res += w[k] * e * e;
  }
  f.r2 = 1 - res / syy;
  return f;
}

class BagnoldProbe : public Probe {
 public:
  explicit BagnoldProbe(const MeasureSpec& s) : spec_(s) {}
  std::string columns() const override { return "z,u,count,mean_speed,kinetic"; }

  std::vector<std::vector<double>> sample(const Simulation& sim) const override {
    const Particles& p = sim.world().particles();
    const Vec3 along = downslope(sim);
    const double bin = layer(sim);
    const double top = sim.scene().domain.hi.z - spec_.base;
    const int layers = std::max(1, int(std::ceil(top / bin)));
    std::vector<double> sum_u(layers, 0), count(layers, 0);
    double total_u = 0, kinetic = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double u = dot(p.v[i], along);
      total_u += u;
      kinetic += 0.5 * p.mass(i) * norm2(p.v[i]);
      const int b = int(std::floor((p.x[i].z - spec_.base) / bin));
      if (b < 0 || b >= layers) continue;
      sum_u[b] += u;
      count[b] += 1;
    }
    const double mean_u = p.size() ? total_u / double(p.size()) : 0.0;
    std::vector<std::vector<double>> rows;
    for (int b = 0; b < layers; ++b)
      rows.push_back({(b + 0.5) * bin, count[b] > 0 ? sum_u[b] / count[b] : 0.0, count[b], mean_u, kinetic});
    return rows;
  }

  // rows: step, time, z, u, count, mean_speed, kinetic.
  std::vector<SummaryRow> summarize(const std::vector<std::vector<double>>& rows, const Simulation& sim) const override {
    const double from = spec_.from >= 0 ? spec_.from : 0.5 * sim.scene().duration;
    // Per sample (step) its mean speed and kinetic energy; per layer its
    // summed velocity and count over the window's samples.
    const double bin = layer(sim), d = 2 * mean_radius(sim);
    std::map<double, std::pair<double, double>> per_sample;  // time -> (mean_speed, kinetic)
    std::map<long, std::pair<double, double>> per_layer;     // layer -> (sum of u count, sum of count)
    for (const std::vector<double>& r : rows) {
      if (r.size() < 7 || r[1] < from) continue;
      per_sample[r[1]] = {r[5], r[6]};
      auto& l = per_layer[std::lround(r[2] / bin - 0.5)];  // z = (layer + 1/2) bin
      l.first += r[3] * r[4];
      l.second += r[4];
    }
    std::vector<SummaryRow> out;
    auto add = [&](const char* quantity, double value, const char* unit) {
      if (std::isfinite(value)) out.push_back({"", quantity, value, unit});
    };
    const std::size_t samples = per_sample.size();
    add("samples", double(samples), "");
    if (samples < 4) return out;
    // Steady state: the two halves of the window.
    double u1 = 0, u2 = 0, k1 = 0, k2 = 0;
    std::size_t k = 0;
    for (const auto& [t, v] : per_sample) {
      (void)t;
      if (k++ < samples / 2)
        u1 += v.first, k1 += v.second;
      else
        u2 += v.first, k2 += v.second;
    }
    const double n1 = double(samples / 2), n2 = double(samples - samples / 2);
    u1 /= n1, u2 /= n2, k1 /= n1, k2 /= n2;
    add("mean_speed", u2, "m/s");
    add("speed_change", (u2 - u1) / u2, "");      // relative change between the window's halves
    add("kinetic_change", (k2 - k1) / k2, "");
    // Depth: the layers' counts as a uniform bulk, h = (sum of counts) bin / bulk count.
    std::vector<double> z, u, n;
    for (const auto& [layer_index, l] : per_layer)
      if (l.second > 0)
        z.push_back((double(layer_index) + 0.5) * bin), u.push_back(l.first / l.second), n.push_back(l.second / double(samples));
    if (z.size() < 4) return out;
    // The bulk's count per layer: the mean of the layers holding at least
    // half the fullest one's (the sparse layers at the surface left out).
    const double fullest = *std::max_element(n.begin(), n.end());
    double bulk = 0, bulk_layers = 0;
    for (double c : n)
      if (c >= 0.5 * fullest) bulk += c, bulk_layers += 1;
    bulk /= bulk_layers;
    double total = 0;
    for (double c : n) total += c;
    const double h = total * bin / bulk;
    add("depth", h / d, "diameters");
    // The fit over the layers from one layer above the base to one below
    // the surface, weighted by their counts; u_0 is the slip at the base.
    std::vector<double> zf, uf, wf;
    for (std::size_t q = 0; q < z.size(); ++q)
      if (z[q] >= bin && z[q] <= h - bin) zf.push_back(z[q]), uf.push_back(u[q]), wf.push_back(n[q]);
    auto fit_exponent = [&](double e) {
      std::vector<double> f(zf.size());
      for (std::size_t q = 0; q < zf.size(); ++q) f[q] = std::pow(h, e) - std::pow(std::max(0.0, h - zf[q]), e);
      return fit_line(f, uf, wf);
    };
    const LineFit bagnold = fit_exponent(1.5), linear = fit_exponent(1.0);
    double best_e = kNaN, best_r2 = -kInfinity();
    for (double e = 1.0; e <= 3.0 + 1e-9; e += 0.01) {
      const LineFit f = fit_exponent(e);
      if (f.r2 > best_r2) best_r2 = f.r2, best_e = e;
    }
    add("layers_fitted", double(zf.size()), "");
    add("bagnold_c", bagnold.c, "m^-0.5/s");
    // Silbert et al.'s form: u = A (2/3) sqrt(g d) (h^(3/2) - (h - z)^(3/2)) / d^(3/2).
    add("bagnold_A", 1.5 * bagnold.c * std::pow(d, 1.5) / std::sqrt(norm(sim.scene().gravity) * d), "");
    add("bagnold_slip", bagnold.a, "m/s");
    add("bagnold_r2", bagnold.r2, "");
    add("linear_r2", linear.r2, "");
    add("best_exponent", best_e, "");
    return out;
  }

 private:
  static double kInfinity() { return std::numeric_limits<double>::infinity(); }
  static Vec3 downslope(const Simulation& sim) {
    const Vec3 g = sim.scene().gravity;
    const double l = std::hypot(g.x, g.y);
    return l > 0 ? Vec3{g.x / l, g.y / l, 0} : Vec3{1, 0, 0};
  }
  static double mean_radius(const Simulation& sim) {
    const Particles& p = sim.world().particles();
    double s = 0;
    for (double R : p.R) s += R;
    return p.size() ? s / double(p.size()) : 0.0;
  }
  double layer(const Simulation& sim) const { return spec_.bin > 0 ? spec_.bin : 2 * mean_radius(sim); }

  MeasureSpec spec_;
};

}  // namespace

std::unique_ptr<Probe> make_bagnold_probe(const MeasureSpec& spec) { return std::make_unique<BagnoldProbe>(spec); }

}  // namespace tinydem
