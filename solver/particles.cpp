#include "particles.hpp"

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

namespace {
template <class T>
void gather(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  gather(x, order);
  gather(v, order);
  gather(w, order);
  gather(q, order);
  gather(R, order);
  gather(inv_m, order);
  gather(inv_I, order);
  gather(id, order);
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
