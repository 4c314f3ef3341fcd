// tinydem's rolling spring (docs/physics.md sections 7 and 15.6) as
// LIGGGHTS' epsd3 rolling model takes it: the values of its rollingStiffness
// and coefficientRollingViscousDamping. Used by the exported decks and by
// the benchmark's twin deck (bench/bench_settle.cpp).
#pragma once
#include <cmath>

namespace tinydem {

// epsd3: k_r = rollingStiffness k_n mu_r^2 R*^2; tinydem's rolling spring
// has k_n R* R_roll (about k_n R*^2): rollingStiffness = 1 / mu_r^2.
inline double epsd3_rolling_stiffness(double mu_r) { return 1 / (mu_r * mu_r); }

// epsd3's dashpot eta 2 sqrt(I_r k_r) against tinydem's c_n R* R_roll with
// c_n = beta sqrt(5 m* k_n), beta the contact's damping ratio: eta = beta
// sqrt(5/1.4) / 2 on a wall (I_r = 1.4 m R^2) and beta sqrt(2.5/0.175) / 8
// between equal spheres.
inline double epsd3_rolling_damping(double beta, bool wall) {
  return wall ? beta * std::sqrt(5 / 1.4) / 2 : beta * std::sqrt(2.5 / 0.175) / 8;
}

}  // namespace tinydem
