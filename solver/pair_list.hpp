// The candidate contacts and their springs (docs/physics.md section 12):
// Verlet lists with a skin, in compressed rows. The pairs of particle i are
// [start[i], start[i+1]), partners ascending: particles j > i with
// |x_i - x_j| < R_i + R_j + skin at the last build, or the mesh elements
// within R_i + R_e + skin of particle i. Each pair finds its spring
// history without a search: a mesh list carries it by pair, the sphere
// pairs of a World name their entry in its SpringPool (solver/spring_pool.hpp).
// How the lists are built lives in solver/fast/neighbor_list.hpp.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/effects.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

constexpr std::uint32_t kNoIndex = 0xffffffffu;

struct PairList {
  std::vector<std::uint32_t> start{0};  // size N + 1
  std::vector<std::uint32_t> other;     // partner particle j > i, or mesh element index
  // Springs by pair: sliding, rolling, twisting (empty when the effect is
  // off, and in a World's sphere pairs, which use slot).
  std::vector<Vec3> u_s, u_r;
  std::vector<double> u_t;
  // A World's sphere pairs: each pair's entry in the World's SpringPool, or
  // kNoIndex where it holds none (its springs are zero). Empty when no
  // effect with a spring is on.
  std::vector<std::uint32_t> slot;
  // With periodic axes, which image of j each pair is (PairImages): the
  // pair's separation is x_i - x_j + shift[image[k]]. Empty without
  // periodic axes, and for the mesh lists (meshes are not imaged).
  std::vector<std::uint8_t> image;

  std::size_t size() const { return other.size(); }
  std::size_t rows() const { return start.size() - 1; }
  // Sizes the springs of the effects on, without clearing them (carry_history writes every one).
  void size_history(unsigned effects) {
    const std::size_t n = other.size();
    u_s.resize((effects & kSliding) ? n : 0);
    u_r.resize((effects & kRolling) ? n : 0);
    u_t.resize((effects & kTwisting) ? n : 0);
  }
  void erase_history(std::size_t k) {
    if (!u_s.empty()) u_s[k] = {};
    if (!u_r.empty()) u_r[k] = {};
    if (!u_t.empty()) u_t[k] = 0;
  }
};

// The images of a periodic domain: code (s_x + 1) + 3 (s_y + 1) + 9 (s_z + 1)
// for j shifted by s_k periods along axis k (s_k in -1, 0, 1; 0 along the
// axes that are not periodic). kSameImage: j itself.
constexpr std::uint8_t kSameImage = 13;
struct PairImages {
  Vec3 shift[27];  // added to x_i - x_j
  Vec3 period;     // domain size along the periodic axes, 0 along the others
  unsigned axes = 0;

  PairImages() = default;
  PairImages(const Box& domain, unsigned periodic) : axes(periodic) {
    for (int k = 0; k < 3; ++k) period[k] = periodic_along(axes, k) ? domain.hi[k] - domain.lo[k] : 0.0;
    for (int c = 0; c < 27; ++c)
      shift[c] = {(c % 3 - 1) * period.x, (c / 3 % 3 - 1) * period.y, (c / 9 - 1) * period.z};
  }
  // The nearest image of j seen from i: for a pair closer than half a
  // period along each periodic axis (every pair in reach, the periods being
  // at least two cell edges), the one image in reach.
  std::uint8_t nearest(const Vec3& x_i, const Vec3& x_j) const {
    int code = 0, place = 1;
    for (int k = 0; k < 3; ++k, place *= 3) {
      const double d = x_i[k] - x_j[k], L = period[k];
      const int s = !periodic_along(axes, k) ? 0 : d > 0.5 * L ? -1 : d < -0.5 * L ? 1 : 0;
      code += (s + 1) * place;
    }
    return std::uint8_t(code);
  }
  // Seen from j: the opposite image.
  static constexpr std::uint8_t reversed(std::uint8_t code) { return std::uint8_t(26 - code); }
};

}  // namespace tinydem
