#include "cell_grid.hpp"

#include <cmath>

namespace tinydem {

CellGrid CellGrid::make(const Box& domain, double min_edge, std::int64_t max_cells) {
  CellGrid g;
  g.domain = domain;
  const Vec3 size = domain.hi - domain.lo;
  const double volume = size.x * size.y * size.z;
  g.edge = std::max(min_edge, std::cbrt(volume / double(max_cells)));
  for (;;) {
    // ceil: the cells cover [lo, lo + n edge], which contains the domain.
    g.nx = std::max(1, static_cast<int>(std::ceil(size.x / g.edge)));
    g.ny = std::max(1, static_cast<int>(std::ceil(size.y / g.edge)));
    g.nz = std::max(1, static_cast<int>(std::ceil(size.z / g.edge)));
    if (g.count() <= max_cells) break;
    g.edge *= 1.1;  // thin domains: cbrt underestimates the edge that fits
  }
  return g;
}

}  // namespace tinydem
