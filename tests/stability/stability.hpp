// Shared checks of the stability suite ("Hard cases stay stable", docs/stability.md).
//
// A Monitor is sampled between steps and keeps the worst value of every
// invariant the suite asserts, with the step where it first went wrong:
//   - every position, velocity, angular velocity and quaternion is finite;
//   - | |q| - 1 | < 1e-12;
//   - every centre is inside its container (the walls of the box, not the
//     domain), to within a tiny tolerance for round-off;
//   - the particle count equals the start count minus World::removed();
//   - the total energy (World::energies().total(), docs/physics.md section 13) never
//     rises above its start by more than a bound each case states and
//     justifies; the rise above the running minimum is recorded too (energy
//     created after dissipation would show there).
// check_invariants() turns the record into Catch2 assertions. Setting
// TINYDEM_STABILITY_REPORT=1 prints the figures each case reached (the
// numbers docs/stability.md quotes); assertions never depend on it.
#pragma once
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "solver/world.hpp"
#include "tests/world_fixtures.hpp"

namespace tinydem::stability {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Energy bound for the gravity-driven cases of the suite at the reference
// step: 1e-2 of the energy scale (energy_scale(): kinetic + elastic + the
// potential energy above the floor). Why: the only legitimate rise of the
// total energy above its start is the integrator's error during contacts,
// which semi-implicit Euler makes transient and first order in dt. Its size
// at the reference step is measured in test_extreme_parameters.cpp on a
// conservative bed (e_n = 1, no friction, 40 particles in a closed box):
// 5.6e-3 of the scale, halving when dt halves (asserted there). A
// dissipative bed loses energy from its first collision on, so 1e-2 (that
// error with a margin of about 2) is what the integrator may add; more is
// energy that the model makes.
constexpr double kEnergyBound = 1e-2;

// TINYDEM_LONG=1 (scripts/test.sh --long) turns on the full-length versions.
inline bool long_runs() {
  const char* s = std::getenv("TINYDEM_LONG");
  return s && std::string(s) == "1";
}

inline bool report_figures() {
  const char* s = std::getenv("TINYDEM_STABILITY_REPORT");
  return s && std::string(s) == "1";
}

// Prints one figure line when TINYDEM_STABILITY_REPORT=1.
template <class... A>
void figure(const char* format, A... args) {
  if (!report_figures()) return;
  std::printf("[stability] ");
  std::printf(format, args...);
  std::printf("\n");
  std::fflush(stdout);
}

// Energy that the scene can turn into motion: kinetic + rotational + elastic
// at the start, plus sum m |g| h with h the height of each centre above the
// floor (the lowest point of the container along g). This is the scale that
// energy errors are compared with; for no gravity it is K + elastic.
inline double energy_scale(const World& w, double floor_height) {
  const Energies e = w.energies();
  const Particles& p = w.particles();
  const Vec3 g = w.config().gravity;
  const double gn = norm(g);
  double pot = 0;
  if (gn > 0) {
    const Vec3 up = (-1.0 / gn) * g;
    for (std::size_t i = 0; i < p.size(); ++i) pot += p.mass(i) * gn * std::max(0.0, dot(up, p.x[i]) - floor_height);
  }
  return e.kinetic + e.rotational + e.elastic + pot;
}

// sum m |g| R: the potential-energy scale of a resting bed (one radius of height each).
inline double mgR_scale(const World& w) {
  const Particles& p = w.particles();
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += p.mass(i) * norm(w.config().gravity) * p.R[i];
  return s;
}

class Monitor {
 public:
  // container: the walls (lo, hi); use kInf for an open side. scale: see energy_scale().
  Monitor(const World& w, const Box& container, double scale)
      : container_(container), scale_(scale), n0_(w.particles().size()), removed0_(w.removed()) {
    const Energies e = w.energies();
    E0_ = e.total();
    running_min_ = E0_;
    max_overlap_ = e.max_overlap_ratio;
  }

  // Samples every invariant; energy only when with_energy (energies() costs a
  // pass over all contacts).
  void sample(const World& w, bool with_energy = true) {
    const Particles& p = w.particles();
    const std::int64_t step = w.step_count();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Quat& q = p.q[i];
      const bool finite = is_finite(p.x[i]) && is_finite(p.v[i]) && is_finite(p.w[i]) && std::isfinite(q.w) &&
                          std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
      if (!finite) {
        if (nonfinite_step_ < 0) nonfinite_step_ = step;
        continue;
      }
      worst_q_ = std::max(worst_q_, std::abs(std::sqrt(norm2(q)) - 1));
      const Vec3& x = p.x[i];
      double out = 0;
      for (int c = 0; c < 3; ++c) out = std::max({out, container_.lo[c] - x[c], x[c] - container_.hi[c]});
      if (out > worst_outside_) {
        worst_outside_ = out;
        if (out > kTiny && outside_step_ < 0) {
          outside_step_ = step;
          outside_at_ = x;
          outside_v_ = p.v[i];
        }
      }
      worst_speed_ = std::max(worst_speed_, norm(p.v[i]));
    }
    if (p.size() + (w.removed() - removed0_) != n0_ && count_step_ < 0) count_step_ = step;
    if (with_energy) {
      const Energies e = w.energies();
      const double E = e.total();
      if (!std::isfinite(E)) {
        if (nonfinite_step_ < 0) nonfinite_step_ = step;
      } else {
        if (E - E0_ > max_rise_) {
          max_rise_ = E - E0_;
          max_rise_step_ = step;
        }
        max_rise_over_min_ = std::max(max_rise_over_min_, E - running_min_);
        max_abs_error_ = std::max(max_abs_error_, std::abs(E - E0_));
        running_min_ = std::min(running_min_, E);
        last_E_ = E;
      }
      max_overlap_ = std::max(max_overlap_, e.max_overlap_ratio);
    }
    ++samples_;
  }

  // Steps n times, sampling after each step (energy every energy_every steps).
  void run(World& w, std::int64_t n, int energy_every = 1) {
    for (std::int64_t k = 0; k < n; ++k) {
      w.step();
      sample(w, energy_every <= 1 || (k + 1) % energy_every == 0 || k + 1 == n);
    }
  }

  static constexpr double kTiny = 1e-12;  // m: round-off allowance on the container walls

  double E0() const { return E0_; }
  double scale() const { return scale_; }
  double max_rise() const { return max_rise_ / scale_; }                    // (max E - E0) / scale
  double max_rise_over_min() const { return max_rise_over_min_ / scale_; }  // (max E - running min E) / scale
  double max_abs_error() const { return max_abs_error_ / scale_; }          // max |E - E0| / scale
  std::int64_t max_rise_step() const { return max_rise_step_; }
  double last_energy() const { return last_E_; }
  double worst_q() const { return worst_q_; }
  double worst_outside() const { return worst_outside_; }
  double max_overlap() const { return max_overlap_; }
  double worst_speed() const { return worst_speed_; }
  std::int64_t nonfinite_step() const { return nonfinite_step_; }
  std::int64_t outside_step() const { return outside_step_; }
  const Vec3& outside_at() const { return outside_at_; }
  const Vec3& outside_v() const { return outside_v_; }
  std::int64_t count_step() const { return count_step_; }
  std::int64_t samples() const { return samples_; }

 private:
  Box container_;
  double scale_;
  std::size_t n0_, removed0_;
  double E0_ = 0, running_min_ = 0, last_E_ = 0;
  double max_rise_ = 0, max_rise_over_min_ = 0, max_abs_error_ = 0;
  std::int64_t max_rise_step_ = -1;
  Vec3 outside_at_, outside_v_;  // the first particle found outside, where and how fast
  double worst_q_ = 0, worst_outside_ = 0, max_overlap_ = 0, worst_speed_ = 0;
  std::int64_t nonfinite_step_ = -1, outside_step_ = -1, count_step_ = -1, samples_ = 0;
};

// The assertions every case makes; energy_tol is the allowed (max E - E0) / scale.
inline void check_invariants(const Monitor& m, double energy_tol, const char* label) {
  INFO(label);
  INFO("samples " << m.samples() << ", first non-finite step " << m.nonfinite_step() << ", worst ||q|-1| "
                  << m.worst_q() << ", worst distance outside the container " << m.worst_outside()
                  << " m (first at step " << m.outside_step() << ", at (" << m.outside_at().x << ", " << m.outside_at().y
                  << ", " << m.outside_at().z << ") moving (" << m.outside_v().x << ", " << m.outside_v().y << ", "
                  << m.outside_v().z << ")), count mismatch at step " << m.count_step());
  INFO("energy: E0 = " << m.E0() << " J, scale " << m.scale() << " J, largest rise " << m.max_rise()
                       << " of the scale at step " << m.max_rise_step() << " (bound " << energy_tol
                       << "), largest rise over the running minimum " << m.max_rise_over_min()
                       << ", largest overlap/R " << m.max_overlap());
  figure("%s: rise %.3e (bound %.1e), rise over min %.3e, overlap/R %.4f, |q|-1 %.1e, outside %.1e m, speed %.3g",
         label, m.max_rise(), energy_tol, m.max_rise_over_min(), m.max_overlap(), m.worst_q(), m.worst_outside(),
         m.worst_speed());
  CHECK(m.samples() > 0);
  CHECK(m.nonfinite_step() == -1);
  CHECK(m.worst_q() < 1e-12);
  CHECK(m.worst_outside() <= Monitor::kTiny);
  CHECK(m.count_step() == -1);
  CHECK(m.max_rise() <= energy_tol);
}

// The five walls of world_fixtures' open_box(lo, hi) bound x, y from both
// sides and z from below only.
inline Box open_box_container(const Vec3& lo, const Vec3& hi) { return {lo, {hi.x, hi.y, kInf}}; }

// A closed box [lo, hi]: open_box plus a lid at z = hi.z, normals inwards.
inline Mesh closed_box(const Vec3& lo, const Vec3& hi) {
  Mesh mesh = test::open_box(lo, hi);
  mesh.elements.push_back(test::rectangle({lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}));
  return mesh;
}

}  // namespace tinydem::stability
