// type = "segregation": how far the small beads of a rotating drum have
// gathered in the core of the bed (radial segregation), from the positions
// and the species of the particles (measure_segregation.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "scenes/run/measure.hpp"

namespace tinydem {

// In the plane normal to `axis` (the drum's axis): the centre c is the
// bed's centre of mass (each particle weighted by its volume R^3), d_i the
// distance of particle i from c, and D the mean of d_i over all particles.
// The two species compared are those of the smallest and the largest mean
// radius ("small" and "large"; on a tie the lower species number is the
// small one); `small` and `large` are their mean d_i over D, and
// index = large - small: 0 for a mixture (both species spread alike), > 0
// when the small ones gather in the core. random_sd is the standard
// deviation of the index over random labellings of the same positions with
// the same counts n_s, n_l of the two species:
//   sd = sqrt(sigma^2 N / (N - 1) (1/n_s + 1/n_l)) / D,
// sigma^2 the variance of d_i over the N = n_s + n_l particles of the two
// species (sampling without replacement). Fewer than two species, or no
// particles: small, large, index and random_sd are NaN.
struct SegregationFigures {
  std::size_t particles = 0;
  Vec3 centre;
  double small = 0, large = 0, index = 0, random_sd = 0;
  std::uint32_t small_species = 0, large_species = 0;
};

SegregationFigures segregation_figures(const std::vector<Vec3>& x, const std::vector<double>& R,
                                       const std::vector<std::uint32_t>& species, const Vec3& axis);

std::unique_ptr<Probe> make_segregation_probe(const MeasureSpec& spec);

}  // namespace tinydem
