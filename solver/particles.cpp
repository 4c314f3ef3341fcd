#include "solver/particles.hpp"

#include <cassert>
#include <cmath>
#include <cstdint>

namespace tinydem {

double sphere_mass(double density, double R) { return 4.0 / 3.0 * M_PI * density * R * R * R; }

void Particles::push_back(const Vec3& x_, double R_, double density, const Vec3& v_, const Vec3& w_,
                          const Quat& q_, std::uint32_t id_, std::uint8_t material_) {
  const double m = sphere_mass(density, R_);
  x.push_back(x_);
  v.push_back(v_);
  w.push_back(w_);
  q.push_back(q_);
  R.push_back(R_);
  inv_m.push_back(1.0 / m);
  inv_I.push_back(1.0 / (0.4 * m * R_ * R_));
  id.push_back(id_);
  material.push_back(material_);
}

// In place, without allocating a copy of each array (fresh copies cost a
// page fault per page on every sort). A compaction moves
// each kept particle down; a permutation is followed cycle by cycle.
void Particles::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  const bool compaction = n < size();
  if (material.size() != size()) material.assign(size(), 0);  // arrays filled by hand: all of material 0
  auto apply = [&](auto& a) {
    if (compaction) {
      for (std::size_t k = 0; k < n; ++k) {
        assert(order[k] >= k && (k == 0 || order[k] > order[k - 1]));
        a[k] = a[order[k]];
      }
    } else {
      std::vector<bool> placed(n, false);
      for (std::size_t start = 0; start < n; ++start) {
        if (placed[start]) continue;
        const auto first = a[start];
        std::size_t k = start;
        for (; order[k] != start; k = order[k]) a[k] = a[order[k]], placed[k] = true;
        a[k] = first, placed[k] = true;
      }
    }
    a.resize(n);
    if (a.capacity() - n > n / 4) a.shrink_to_fit();  // once, after push_back's growth or a large compaction
  };
  // The arrays are independent: each is moved by one thread, the largest
  // first, for more particles than a team of threads costs to wake (the
  // threshold of solver/fast/parallel.hpp).
  constexpr std::int64_t kParallelMin = 2048;
#pragma omp parallel for schedule(dynamic, 1) if (std::int64_t(n) > kParallelMin)
  for (int a = 0; a < 9; ++a) switch (a) {
      case 0: apply(q); break;
      case 1: apply(x); break;
      case 2: apply(v); break;
      case 3: apply(w); break;
      case 4: apply(R); break;
      case 5: apply(inv_m); break;
      case 6: apply(inv_I); break;
      case 7: apply(id); break;
      default: apply(material); break;
    }
}

std::uint64_t state_hash(const Particles& p, bool with_q) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const unsigned char* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  mix(p.x.data(), p.x.size() * sizeof(Vec3));
  mix(p.v.data(), p.v.size() * sizeof(Vec3));
  mix(p.w.data(), p.w.size() * sizeof(Vec3));
  if (with_q) mix(p.q.data(), p.q.size() * sizeof(Quat));
  mix(p.id.data(), p.id.size() * sizeof(std::uint32_t));
  return h;
}

}  // namespace tinydem
