#include "particles.hpp"

#include <cassert>
#include <cmath>

namespace tinydem {

double sphere_mass(double density, double R) { return 4.0 / 3.0 * M_PI * density * R * R * R; }

void Particles::push_back(const Vec3& x_, double R_, double density, const Vec3& v_, const Vec3& w_,
                          const Quat& q_, std::uint32_t id_) {
  const double m = sphere_mass(density, R_);
  x.push_back(x_);
  v.push_back(v_);
  w.push_back(w_);
  q.push_back(q_);
  R.push_back(R_);
  inv_m.push_back(1.0 / m);
  inv_I.push_back(1.0 / (0.4 * m * R_ * R_));
  id.push_back(id_);
}

// In place, without allocating a copy of each array (on a sort of 100,000
// particles, fresh copies cost 30 ms in page faults). A compaction moves
// each kept particle down; a permutation is followed cycle by cycle.
void Particles::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  auto move = [&](std::size_t to, std::size_t from) {
    x[to] = x[from], v[to] = v[from], w[to] = w[from], q[to] = q[from];
    R[to] = R[from], inv_m[to] = inv_m[from], inv_I[to] = inv_I[from], id[to] = id[from];
  };
  if (n < size()) {
    for (std::size_t k = 0; k < n; ++k) {
      assert(order[k] >= k && (k == 0 || order[k] > order[k - 1]));
      move(k, order[k]);
    }
  } else {
    std::vector<bool> placed(n, false);
    for (std::size_t start = 0; start < n; ++start) {
      if (placed[start] || order[start] == start) continue;
      const Vec3 x0 = x[start], v0 = v[start], w0 = w[start];
      const Quat q0 = q[start];
      const double R0 = R[start], inv_m0 = inv_m[start], inv_I0 = inv_I[start];
      const std::uint32_t id0 = id[start];
      std::size_t k = start;
      for (; order[k] != start; k = order[k]) {
        move(k, order[k]);
        placed[k] = true;
      }
      x[k] = x0, v[k] = v0, w[k] = w0, q[k] = q0, R[k] = R0, inv_m[k] = inv_m0, inv_I[k] = inv_I0, id[k] = id0;
      placed[k] = true;
    }
  }
  x.resize(n), v.resize(n), w.resize(n), q.resize(n), R.resize(n), inv_m.resize(n), inv_I.resize(n), id.resize(n);
  if (x.capacity() - n > n / 4) {  // once, after the growth of push_back, or after a large compaction
    x.shrink_to_fit(), v.shrink_to_fit(), w.shrink_to_fit(), q.shrink_to_fit(), R.shrink_to_fit();
    inv_m.shrink_to_fit(), inv_I.shrink_to_fit(), id.shrink_to_fit();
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
