#include "solver/fast/cell_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "solver/fast/parallel.hpp"

namespace tinydem {

CellGrid CellGrid::make(const Box& domain, double min_edge, std::int64_t max_cells, unsigned periodic) {
  CellGrid g;
  g.domain = domain;
  g.periodic = periodic;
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
  g.cell = {g.edge, g.edge, g.edge};
  // Along a periodic axis whole cells tile the period: floor(L / edge) of
  // them, each at least edge.
  int* n[3] = {&g.nx, &g.ny, &g.nz};
  for (int k = 0; k < 3; ++k)
    if (periodic_along(periodic, k)) {
      *n[k] = std::max(1, static_cast<int>(std::floor(size[k] / g.edge)));
      g.cell[k] = size[k] / *n[k];
    }
  return g;
}

namespace {

int index_bits(std::size_t n) {  // bits that index n items
  int bits = 0;
  while (bits < 32 && (std::uint64_t(1) << bits) < n) ++bits;
  return bits;
}

}  // namespace

// The keys number the cells with each column of tiles padded to kTile x
// kTile: at most kTile^2 = 64 places per cell (a column of one cell), kept
// below 2^(64 - index bits) with a factor 4 to spare.
std::int64_t tile_order_max_cells(std::size_t n) {
  return (std::int64_t(1) << (62 - index_bits(n))) / (kTile * kTile * 4);
}

void tile_order(const CellGrid& grid, const std::vector<Vec3>& x, std::vector<std::uint64_t>& keys,
                std::vector<std::uint32_t>& order) {
  const std::int64_t n = std::int64_t(x.size());
  const std::int64_t tiles_x = (grid.nx + kTile - 1) / kTile;
  // Key and index packed in one word: the key above, the index below.
  const int shift = index_bits(x.size());
  assert(grid.count() <= tile_order_max_cells(x.size()));
  keys.resize(x.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::int64_t i = 0; i < n; ++i) {
    int cx, cy, cz;
    grid.coords(x[i], cx, cy, cz);
    const std::int64_t tile = std::int64_t(cy / kTile) * tiles_x + cx / kTile;
    const std::int64_t inside = (std::int64_t(cz) * kTile + cy % kTile) * kTile + cx % kTile;
    keys[i] = std::uint64_t(tile * std::int64_t(grid.nz) * kTile * kTile + inside) << shift | std::uint64_t(i);
  }
  // Keys with indices are distinct: one order. After the first sort the
  // particles are nearly in it, which std::sort goes through fast.
  std::sort(keys.begin(), keys.end());
  order.resize(x.size());
  const std::uint64_t index_mask = (std::uint64_t(1) << shift) - 1;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::int64_t k = 0; k < n; ++k) order[k] = std::uint32_t(keys[k] & index_mask);
}

std::vector<std::uint32_t> tile_order(const CellGrid& grid, const std::vector<Vec3>& x) {
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> order;
  tile_order(grid, x, keys, order);
  return order;
}

}  // namespace tinydem
