#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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

std::vector<std::uint32_t> tile_order(const CellGrid& grid, const std::vector<Vec3>& x) {
  const std::int64_t tiles_x = (grid.nx + kTile - 1) / kTile;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    int cx, cy, cz;
    grid.coords(x[i], cx, cy, cz);
    const std::int64_t tile = std::int64_t(cy / kTile) * tiles_x + cx / kTile;
    const std::int64_t inside = (std::int64_t(cz) * kTile + cy % kTile) * kTile + cx % kTile;
    keyed[i] = {std::uint64_t(tile * std::int64_t(grid.nz) * kTile * kTile + inside), std::uint32_t(i)};
  }
  std::sort(keyed.begin(), keyed.end());  // keys with indices are distinct: one order
  std::vector<std::uint32_t> order(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace tinydem
