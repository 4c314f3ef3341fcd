// The two normal-force variants of a material (docs/physics.md sections
// 4.3, 5.2, 15.3): "signed" keeps the attractive end of a damped contact and
// bounds friction by mu |F_n|; "floored" stops the force at zero, bounds
// friction by mu max(F_n, 0) and recalibrates the damping. Both against the
// model's own equation of motion, the rigid-body impulse and the closed form
// of the attractive impulse.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "same_bits.hpp"
#include "child_process.hpp"
#include "input_errors.hpp"
#include "scenes/scene_file/scene.hpp"
#include "solver/contact.hpp"
#include "solver/timestep.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

Material with_normal_force(Material m, NormalForce f) {
  m.normal_force = f;
  return m;
}

// The normal motion of a Hertz contact with the model's damping, in units
// where m* = v = 1 and F = x^(3/2) + sqrt(5) beta x^(1/4) x' (docs/physics.md
// sections 4.2, 4.3: c_n = beta sqrt(5 m* k_n)), by RK4 with 200,000 steps
// per contact time, from first touch to the end of the contact: where the
// overlap vanishes (signed), or the force (floored). Returns the rebound
// speed over the approach speed. This is the equation the solver
// discretises, integrated without it.
double model_restitution(double beta, bool floored) {
  const double b = std::sqrt(5.0) * beta;
  auto force = [&](double x, double v) { return x > 0 ? std::pow(x, 1.5) + b * std::pow(x, 0.25) * v : 0.0; };
  auto accel = [&](double x, double v) {
    const double f = force(x, v);
    return floored ? -std::max(f, 0.0) : -f;
  };
  const double h = 3.3 / 200000;  // the contact lasts about 3.2 in these units
  double x = 0, v = 1;
  for (int k = 0; k < 10000000; ++k) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v < 0 && (x <= 0 || (floored && force(x, v) <= 0))) break;
  }
  return -v;
}

Mesh floor_mesh() {
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  return mesh;
}

// A sphere dropped on a rigid floor at (v_t, 0, -v_n) until it leaves it,
// recording the normal force of each step (World::contacts: the force the
// next step applies).
struct Bounce {
  Vec3 v, w;
  double normal_impulse = 0;      // sum F_n dt
  double abs_normal_impulse = 0;  // sum |F_n| dt
  double least_normal_force = 0;  // the most attractive F_n seen
  int steps = 0;
};

Bounce bounce(const Material& m, double R, double v_n, double v_t, unsigned effects, double steps_per_contact) {
  const double t_c = hertz_contact_time(sphere_mass(m.density, R), R, m.young / (1 - m.poisson * m.poisson), v_n);
  World w(test_config(m, t_c / steps_per_contact, effects | kMesh), floor_mesh());
  w.add_particle({0, 0, R + 0.5 * v_n * t_c / steps_per_contact}, R, {v_t, 0, -v_n});
  Bounce b;
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    const std::vector<ContactReport> c = w.contacts();
    for (const ContactReport& r : c) {
      b.normal_impulse += r.normal_force * w.dt();
      b.abs_normal_impulse += std::fabs(r.normal_force) * w.dt();
      b.least_normal_force = std::min(b.least_normal_force, r.normal_force);
    }
    w.step();
    const bool in_contact = w.particles().x[0].z < R;
    touched |= in_contact;
    b.steps += in_contact;
    if (touched && !in_contact) break;
  }
  b.v = w.particles().v[0];
  b.w = w.particles().w[0];
  return b;
}

using tinydem::test::same_bits;

}  // namespace

TEST_CASE("floored normal force: the damping calibration against the model's equation of motion", "[friction]") {
  // floored_restitution is a closed form (docs/physics.md section 4.3); the
  // RK4 integration knows nothing of it.
  for (double beta : {0.05, 0.3, 0.8, 1.5}) {
    INFO("beta = " << beta);
    CHECK(floored_restitution(beta) == Approx(model_restitution(beta, true)).epsilon(1e-5));
  }
  CHECK(floored_restitution(1.0) == Approx(0.5 * (floored_restitution(1 - 1e-9) + floored_restitution(1 + 1e-9))));
  for (double e : {0.05, 0.1, 0.5, 0.9, 0.99}) {
    INFO("e_n = " << e);
    const double beta = floored_damping_ratio(e);
    CHECK(floored_restitution(beta) == Approx(e).epsilon(1e-14));
    CHECK(model_restitution(beta, true) == Approx(e).epsilon(1e-5));
    // The signed variant's beta is exact for its own contact end (section 4.3);
    // floored with that beta, a contact would rebound faster.
    CHECK(model_restitution(damping_ratio(e), false) == Approx(e).epsilon(1e-5));
    CHECK(beta > damping_ratio(e));
  }
  CHECK(floored_damping_ratio(1.0) == 0.0);
  const Material m = with_normal_force(test_material(0.5), NormalForce::Floored);
  CHECK(make_contact_law(m, m).beta == floored_damping_ratio(0.5));
  CHECK(make_contact_law(m, m).F_n_min == 0.0);
  CHECK(make_contact_law(test_material(0.5), test_material(0.5)).beta == damping_ratio(0.5));
}

TEST_CASE("a single normal impact gives the set restitution with either normal force", "[friction]") {
  // The dashpot makes the step first order in dt: at t_c/2000 the rebound
  // is 1.2e-3 of e_n below it at e_n = 0.1, 1.1e-4 at 0.5, 1e-5 at 0.9, in
  // either variant; the check allows 2e-3.
  const double R = 0.005, v = 1.0;
  for (NormalForce f : {NormalForce::Signed, NormalForce::Floored})
    for (double e : {0.1, 0.5, 0.9}) {
      const Material m = with_normal_force(test_material(e), f);
      const Bounce b = bounce(m, R, v, 0, 0, 2000);
      INFO((f == NormalForce::Floored ? "floored" : "signed") << ", e_n = " << e << ": rebound " << b.v.z / v);
      CHECK(b.v.z / v == Approx(e).epsilon(2e-3));
      if (f == NormalForce::Floored)
        CHECK(b.least_normal_force >= 0.0);
      else
        CHECK(b.least_normal_force < 0.0);  // the attractive end
    }
}

TEST_CASE("oblique impact in gross sliding: the friction impulse with either normal force", "[friction]") {
  // A sphere sliding throughout the contact (v_t > 3.5 mu (1+e) v_n) takes
  // the friction impulse mu sum |F_n| dt. Floored, sum |F_n| dt = sum F_n dt =
  // m (1+e) v_n: the rigid-body impulse mu (1+e) m v_n. Signed, the
  // attractive end adds twice its impulse: through the map of section 4.3 it
  // is the slowing from the speed where the force vanishes, the floored
  // restitution of the same beta, to e_n, so that
  //   sum |F_n| dt = m v_n (1 + 2 floored_restitution(beta) - e_n),
  // 6.7% above (1+e) m v_n at e_n = 0.5.
  const double R = 0.005, v_n = 1.0, v_t = 5.0, mu = 0.1, e = 0.5;
  Material base = test_material(e, mu);
  base.young = 1e10;  // the lever arm R - delta/2 is R to 0.2%
  REQUIRE(v_t > 3.5 * mu * (1 + e) * v_n);
  const double mass = sphere_mass(base.density, R);
  const double rigid = mu * (1 + e) * v_n;  // friction impulse per unit mass, rigid body
  const double beta = damping_ratio(e);
  const double signed_ratio = (1 + 2 * floored_restitution(beta) - e) / (1 + e);
  REQUIRE(signed_ratio == Approx(1.067).epsilon(1e-3));

  for (NormalForce f : {NormalForce::Floored, NormalForce::Signed}) {
    const bool floored = f == NormalForce::Floored;
    const Bounce b = bounce(with_normal_force(base, f), R, v_n, v_t, kRotation | kSliding, 2000);
    const double friction = v_t - b.v.x;  // friction impulse per unit mass
    INFO((floored ? "floored" : "signed") << ": friction impulse / mu (1+e) m v_n = " << friction / rigid
                                          << ", rebound " << b.v.z);
    // The force history: friction is mu |F_n| in every step of the contact.
    CHECK(friction == Approx(mu * b.abs_normal_impulse / mass).epsilon(1e-9));
    CHECK(b.normal_impulse / mass == Approx(v_n + b.v.z).epsilon(1e-9));
    // Against the closed forms: measured 0.99996 (floored; the rebound is
    // 0.49994 at this step) and 1.06702 (signed, for 1.06704).
    CHECK(friction / rigid == Approx(floored ? 1.0 : signed_ratio).epsilon(1e-4));
    // Spin: r_i/R of 5/2 friction / R, r_i = R - delta/2 (docs/physics.md
    // section 15.4): 0.11% below it.
    CHECK(b.w.y == Approx(2.5 * friction / R).epsilon(0.003));
    CHECK(b.w.y < 2.5 * friction / R);
  }
}

TEST_CASE("floored normal force: the same bits on 1 and 2 threads, on the plain path and after a restore",
          "[friction][batched]") {
  auto run = [](int threads, bool batched, bool restore = false) {
    WorldConfig c = test_config(with_normal_force(test_material(0.5, 0.4), NormalForce::Floored), 5e-6, kAllEffects);
    c.gravity = {0, 0, -9.81};
    c.block_size = 32;
    c.parallel_min = 0;  // two threads, however few particles
    c.sort_interval = 200;
    c.batched = batched;
    c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    World w(c, open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2}));
    add_random_particles(w, 300, {{-0.03, -0.03, 0.0}, {0.03, 0.03, 0.06}}, 0.002, 0.005, 2.0);
    w.steps(500);
    if (restore) {  // a World made anew from the scene, continued from the state
      World fresh(c, open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2}));
      fresh.restore(w.state());
      w = fresh;
    }
    w.steps(500);
    omp_set_num_threads(before);
    return w;
  };
  const World one = run(1, true), two = run(2, true), plain = run(1, false), restored = run(2, true, true);
  REQUIRE(one.energies().contacts > 10);
  for (const World* o : {&two, &plain, &restored}) {
    CHECK(same_bits(one.particles().x, o->particles().x));
    CHECK(same_bits(one.particles().v, o->particles().v));
    CHECK(same_bits(one.particles().w, o->particles().w));
    CHECK(same_bits(one.particles().id, o->particles().id));
  }
}

TEST_CASE("the scene key material.normal_force: signed by default, floored on request, nothing else", "[friction]") {
  const tinydem_test::TempDir tmp;
  const std::string path = tmp.write("scene.toml",
                                     "[run]\nduration = 0.01\nframes = 2\ndomain = [[-1, -1, -1], [1, 1, 1]]\n"
                                     "[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n");
  CHECK(read_scene(path).material.normal_force == NormalForce::Signed);
  CHECK(read_scene(path, {"material.normal_force=\"signed\""}).material.normal_force == NormalForce::Signed);
  CHECK(read_scene(path, {"material.normal_force=\"floored\""}).material.normal_force == NormalForce::Floored);
  const std::string bad = tinydem_test::input_error([&] { read_scene(path, {"material.normal_force=\"clamped\""}); });
  tinydem_test::check_message(bad, {"material.normal_force", "clamped", "signed", "floored"});
}
