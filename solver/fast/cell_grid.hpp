// Linked cells over the scene's domain box (docs/physics.md section 12). The grid is
// sized by the domain, never by where the particles are; its cells are at
// least the requested edge, and made larger if the domain would need more
// than max_cells of them.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/vec3.hpp"

namespace tinydem {

struct CellGrid {
  Box domain;
  double edge = 1;  // the smallest cell edge
  // Each axis's cell edge: edge, except along a periodic axis, where the
  // cells tile the period exactly (n whole cells of at least edge).
  Vec3 cell{1, 1, 1};
  int nx = 1, ny = 1, nz = 1;
  unsigned periodic = 0;  // the axes along which the cells wrap (kPeriodicX, ...)

  static CellGrid make(const Box& domain, double min_edge, std::int64_t max_cells = 1 << 22, unsigned periodic = 0);

  std::int64_t count() const { return std::int64_t(nx) * ny * nz; }
  int coord(double p, double lo, double step, int n) const {
    const int c = static_cast<int>((p - lo) / step);
    return std::clamp(c, 0, n - 1);
  }
  void coords(const Vec3& p, int& cx, int& cy, int& cz) const {
    cx = coord(p.x, domain.lo.x, cell.x, nx);
    cy = coord(p.y, domain.lo.y, cell.y, ny);
    cz = coord(p.z, domain.lo.z, cell.z, nz);
  }
  std::int64_t index(int cx, int cy, int cz) const { return (std::int64_t(cz) * ny + cy) * nx + cx; }
  std::int64_t index(const Vec3& p) const {
    int cx, cy, cz;
    coords(p, cx, cy, cz);
    return index(cx, cy, cz);
  }
};

// The order the solver keeps its particles in: the grid's cells in columns
// of kTile x kTile cells across and the grid's whole height, column after
// column, each column's cells layer by layer (z, then y, then x); particles
// of one cell by index. order[k] is the particle to put at k. A run of
// consecutive particles (a force block) is then a few layers of one column:
// its vertical contacts and most of its lateral ones stay inside it. In
// plain row-by-row order a block is part of one layer, and every contact
// with the layer above goes to another block, through memory (the
// deferred reactions of step_machinery.hpp).
constexpr int kTile = 8;
// keys: scratch, kept by the caller (fresh pages cost a kernel fault each).
// Each key is the particle's place in the order above packed with its index
// in one word, so the grid may have at most tile_order_max_cells(x.size())
// cells.
void tile_order(const CellGrid& grid, const std::vector<Vec3>& x, std::vector<std::uint64_t>& keys,
                std::vector<std::uint32_t>& order);
std::vector<std::uint32_t> tile_order(const CellGrid& grid, const std::vector<Vec3>& x);
// The most cells a grid for tile_order of n points may have (2^54 / n,
// about: it binds only beyond 60 million points at 8 cells per point).
std::int64_t tile_order_max_cells(std::size_t n);

}  // namespace tinydem
