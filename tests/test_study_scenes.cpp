// The accuracy study's rows on scene files (scenes/study/scene_rows.cpp,
// scenes/study/sweep_scenes.cpp): the Beverloo fit against exact synthetic data,
// the table of rows, and rows run in process on the marble run's quick form.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "scenes/scene_file/builtin_scenes.hpp"
#include "scenes/study/beverloo.hpp"
#include "scenes/study/scene_rows.hpp"
#include "scenes/study/scene_run.hpp"
#include "scenes/study/sweeps.hpp"
#include "solver/effects.hpp"

using namespace tinydem;
using namespace tinydem::study;

TEST_CASE("study: the Beverloo fit recovers C and the exponent of exact synthetic rates", "[study]") {
  const double rho_b = 1500, g = 9.81, d = 0.00225, k = 1.5;
  const std::vector<double> D = {0.003, 0.01, 0.013, 0.016, 0.019};  // the first is below k d: left out
  std::vector<double> W;
  for (double x : D) W.push_back(x > k * d ? 0.58 * rho_b * std::sqrt(g) * std::pow(x - k * d, 2.5) : 0.0);
  const BeverlooFit f = fit_beverloo(D, W, rho_b, g, d, k);
  CHECK(f.points == 4);
  CHECK(f.C == Approx(0.58).epsilon(1e-12));
  CHECK(f.exponent == Approx(2.5).epsilon(1e-10));
  CHECK(beverloo_rate(f.C, rho_b, g, 0.013, d, k) == Approx(W[2]).epsilon(1e-12));
  CHECK(f.prefactor * std::pow(0.013 - k * d, f.exponent) == Approx(W[2]).epsilon(1e-9));

  // Rates going as (D - k d)^3: the free exponent finds 3, and C (with 5/2)
  // is the geometric mean of W / (rho_b sqrt(g) (D - k d)^(5/2)).
  std::vector<double> W3;
  double log_sum = 0;
  for (std::size_t i = 1; i < D.size(); ++i) {
    W3.push_back(2.0 * std::pow(D[i] - k * d, 3));
    log_sum += std::log(W3.back() / (rho_b * std::sqrt(g) * std::pow(D[i] - k * d, 2.5)));
  }
  const BeverlooFit f3 = fit_beverloo({D.begin() + 1, D.end()}, W3, rho_b, g, d, k);
  CHECK(f3.exponent == Approx(3.0).epsilon(1e-10));
  CHECK(f3.prefactor == Approx(2.0).epsilon(1e-9));
  CHECK(f3.C == Approx(std::exp(log_sum / 4)).epsilon(1e-12));

  CHECK(std::isnan(fit_beverloo({0.01}, {0.02}, rho_b, g, d, k).exponent));  // one point: no slope
  CHECK(fit_beverloo({0.01, 0.02}, {NAN, -1.0}, rho_b, g, d, k).points == 0);
}

TEST_CASE("study: every scene row reads, and the effect rows switch what their labels say", "[study]") {
  CHECK(effects_toml(kRotation | kSliding | kMesh) == "[\"rotation\", \"sliding\"]");
  CHECK(effects_toml(kAllEffects) == "[\"rotation\", \"sliding\", \"rolling\", \"twisting\", \"drag\"]");
  int effect_rows = 0, quick_rows = 0;
  for (const SceneRow& row : scene_rows()) {
    INFO(row.scene << ": " << row.label);
    const Scene s = read_scene(resolve_scene(row.scene), row.overrides, row.scene_quick);  // no InputError
    quick_rows += row.quick;
    if (row.sweep != "effects" || row.scene == "pour") continue;
    ++effect_rows;
    const Scene own = read_scene(resolve_scene(row.scene), {}, true);
    if (row.label == "- rolling") CHECK(s.effects == (own.effects & ~kRolling));
    if (row.label == "+ twisting") CHECK(s.effects == (own.effects | kTwisting));
    if (row.label.rfind("+ drag", 0) == 0) {
      CHECK((s.effects & kDrag));
      CHECK(s.material.viscosity > 0);
    }
    if (row.label.rfind("- rotation", 0) == 0) CHECK(!(s.effects & (kRotation | kRolling | kTwisting)));
  }
  CHECK(effect_rows == 4 * 6);  // four scenes: their set, - rolling, - sliding, - rotation, + twisting, + drag
  CHECK(quick_rows == 6);       // the marble run's: `tinydem study --quick` runs them
}

TEST_CASE("study: scene rows on the marble run's quick form measure its rolling", "[study]") {
  auto row = [](const std::string& label) {
    for (const SceneRow& r : scene_rows())
      if (r.sweep == "effects" && r.scene == "marble_run" && r.label.rfind(label, 0) == 0) return r;
    FAIL("no marble_run row " << label);
    return SceneRow{};
  };
  auto run = [](const SceneRow& r) {
    std::vector<double> values;
    run_scene(read_scene(resolve_scene(r.scene), r.overrides, r.scene_quick), {},
              [&](const Simulation& sim, const Summary& summary) {
                for (const SceneOutcome& o : r.outcomes) values.push_back(o.measure(sim, summary));
              });
    return values;
  };
  const SceneRow own = row("scene's set"), smooth = row("- sliding");
  REQUIRE(own.outcomes.size() == 3);  // spin ratio, mean travel time, marbles in the box
  const std::vector<double> a = run(own), b = run(smooth);
  // Rolling without slipping on the straight: omega R / v = 1.
  CHECK(a[0] == Approx(1).epsilon(0.02));
  CHECK(a[2] == 5);
  // The straight alone (0.5 m at slope 0.1), rolling from rest at 5/7 g sin(a),
  // takes sqrt(2 L / a) = 1.2 s: the whole run takes longer.
  const double L = std::hypot(0.5, 0.05), sin_a = 0.05 / L;
  CHECK(a[1] > std::sqrt(2 * L / (5.0 / 7.0 * 9.81 * sin_a)));
  // Without sliding friction nothing makes the marbles spin, and they slide
  // faster than they roll (g sin(a) instead of 5/7 of it).
  CHECK(b[0] < 0.01);
  CHECK(b[1] < a[1]);
}
