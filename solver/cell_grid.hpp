// Linked cells over the scene's domain box (spec section 9). The grid is
// sized by the domain, never by where the particles are; its cells are at
// least the requested edge, and made larger if the domain would need more
// than max_cells of them.
#pragma once
#include <algorithm>
#include <cstdint>

#include "vec3.hpp"

namespace tinydem {

struct CellGrid {
  Box domain;
  double edge = 1;
  int nx = 1, ny = 1, nz = 1;

  static CellGrid make(const Box& domain, double min_edge, std::int64_t max_cells = 1 << 22);

  std::int64_t count() const { return std::int64_t(nx) * ny * nz; }
  int coord(double p, double lo, int n) const {
    const int c = static_cast<int>((p - lo) / edge);
    return std::clamp(c, 0, n - 1);
  }
  void coords(const Vec3& p, int& cx, int& cy, int& cz) const {
    cx = coord(p.x, domain.lo.x, nx);
    cy = coord(p.y, domain.lo.y, ny);
    cz = coord(p.z, domain.lo.z, nz);
  }
  std::int64_t index(int cx, int cy, int cz) const { return (std::int64_t(cz) * ny + cy) * nx + cx; }
  std::int64_t index(const Vec3& p) const {
    int cx, cy, cz;
    coords(p, cx, cy, cz);
    return index(cx, cy, cz);
  }
};

}  // namespace tinydem
