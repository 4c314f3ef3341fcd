// The candidate contacts and their springs (docs/physics.md section 12):
// Verlet lists with a skin, in compressed rows. The pairs of particle i are
// [start[i], start[i+1]), partners ascending: particles j > i with
// |x_i - x_j| < R_i + R_j + skin at the last build, or the mesh elements
// within R_i + R_e + skin of particle i. Each pair carries its spring
// history, so history lookups never search. How the lists are built lives
// in solver/fast/neighbor_list.hpp.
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
  std::vector<Vec3> u_s, u_r;           // sliding and rolling springs (empty when the effect is off)
  std::vector<double> u_t;              // twisting spring (empty when off)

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

}  // namespace tinydem
