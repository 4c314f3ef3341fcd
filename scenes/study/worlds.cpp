#include "scenes/study/worlds.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tinydem::study {

Material bead_material() {
  Material m;
  m.density = 2500;
  m.young = kDefaultYoung;
  m.poisson = 0.3;
  m.restitution = 0.5;
  m.sliding_friction = 0.4;
  m.rolling_friction = 0.05;
  m.twisting_friction = 2.0 / 3.0 * 0.4;
  return m;
}

namespace {
Element rectangle(const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  return e;
}
}  // namespace

Mesh box_mesh(const Vec3& lo, const Vec3& hi, bool closed) {
  Mesh mesh;
  mesh.groups.push_back({});
  const Vec3 a = lo, b{hi.x, lo.y, lo.z}, d{lo.x, hi.y, lo.z}, top{lo.x, lo.y, hi.z};
  mesh.elements.push_back(rectangle(a, b, d));                                            // floor
  mesh.elements.push_back(rectangle(a, d, top));                                          // x = lo
  mesh.elements.push_back(rectangle(b, {hi.x, lo.y, hi.z}, {hi.x, hi.y, lo.z}));          // x = hi
  mesh.elements.push_back(rectangle(a, top, b));                                          // y = lo
  mesh.elements.push_back(rectangle(d, {hi.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}));          // y = hi
  if (closed) mesh.elements.push_back(rectangle(top, {lo.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}));  // lid
  return mesh;
}

double packing_fraction(const Particles& p, const Box& region, double h) {
  const int nx = std::max(1, int(std::lround((region.hi.x - region.lo.x) / h)));
  const int ny = std::max(1, int(std::lround((region.hi.y - region.lo.y) / h)));
  const int nz = std::max(1, int(std::lround((region.hi.z - region.lo.z) / h)));
  const double hx = (region.hi.x - region.lo.x) / nx, hy = (region.hi.y - region.lo.y) / ny,
               hz = (region.hi.z - region.lo.z) / nz;
  std::vector<std::uint8_t> solid(std::size_t(nx) * ny * nz, 0);
  auto range = [](double c, double R, double lo, double step, int n, int& a, int& b) {
    a = std::max(0, int(std::floor((c - R - lo) / step - 0.5)));
    b = std::min(n - 1, int(std::ceil((c + R - lo) / step - 0.5)));
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 c = p.x[i];
    const double R = p.R[i], R2 = R * R;
    int x0, x1, y0, y1, z0, z1;
    range(c.x, R, region.lo.x, hx, nx, x0, x1);
    range(c.y, R, region.lo.y, hy, ny, y0, y1);
    range(c.z, R, region.lo.z, hz, nz, z0, z1);
    for (int k = z0; k <= z1; ++k) {
      const double dz = region.lo.z + (k + 0.5) * hz - c.z;
      for (int j = y0; j <= y1; ++j) {
        const double dy = region.lo.y + (j + 0.5) * hy - c.y;
        for (int l = x0; l <= x1; ++l) {
          const double dx = region.lo.x + (l + 0.5) * hx - c.x;
          if (dx * dx + dy * dy + dz * dz <= R2) solid[(std::size_t(k) * ny + j) * nx + l] = 1;
        }
      }
    }
  }
  std::size_t filled = 0;
  for (std::uint8_t s : solid) filled += s;
  return double(filled) / double(solid.size());
}

}  // namespace tinydem::study

#include <cstring>
#include <limits>
#include <unordered_map>

namespace tinydem::study {

namespace {
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
}  // namespace

bool same_state(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  return same_bits(p.x, q.x) && same_bits(p.v, q.v) && same_bits(p.w, q.w) && same_bits(p.q, q.q) &&
         same_bits(p.id, q.id);
}

double largest_position_difference(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  if (p.size() != q.size()) return std::numeric_limits<double>::infinity();
  std::unordered_map<std::uint32_t, std::size_t> row;
  for (std::size_t i = 0; i < q.size(); ++i) row[q.id[i]] = i;
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto it = row.find(p.id[i]);
    if (it == row.end()) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, norm(p.x[i] - q.x[it->second]));
  }
  return worst;
}

}  // namespace tinydem::study
