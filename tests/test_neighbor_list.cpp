// build_pair_list finds each pair from one side only (its own cell and the
// 13 neighbour cells after it): the list must still be every pair j > i
// within reach, each row ascending, checked here against all n(n-1)/2 pairs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "solver/fast/cell_grid.hpp"
#include "solver/fast/neighbor_list.hpp"

using namespace tinydem;

namespace {

// Particles in the box [lo - 0.01, hi + 0.01]: some lie outside the domain,
// in the clamped edge cells. Indices are in no spatial order (as between
// sorts), and a third of the spheres sit on a few points, so that cells
// hold many and some centres coincide.
Particles scatter(std::size_t n, const Box& d, double r_min, double r_max, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(d.lo.x - 0.01, d.hi.x + 0.01), uy(d.lo.y - 0.01, d.hi.y + 0.01),
      uz(d.lo.z - 0.01, d.hi.z + 0.01), ur(r_min, r_max);
  Particles p;
  const Vec3 spots[3] = {d.lo, 0.5 * (d.lo + d.hi), d.hi};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = i % 3 == 0 ? spots[(i / 3) % 3] + Vec3{0, 0, 1e-4 * double(i % 7)}
                              : Vec3{ux(rng), uy(rng), uz(rng)};
    p.push_back(x, ur(rng), 1000, {}, {}, {}, std::uint32_t(i));
  }
  return p;
}

// scratch: as a World keeps it from rebuild to rebuild.
void check_against_all_pairs(const Particles& p, const Box& domain, double edge, double skin, ListScratch& scratch) {
  const CellGrid grid = CellGrid::make(domain, edge);
  CellBins bins;
  bins.build(grid, p.x, scratch);
  PairList list;
  build_pair_list(grid, bins, p, skin, list, scratch);
  const std::size_t n = p.size();
  REQUIRE(list.rows() == n);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> row;
    for (std::size_t j = i + 1; j < n; ++j) {
      const double reach = p.R[i] + p.R[j] + skin;
      if (norm2(p.x[i] - p.x[j]) < reach * reach) row.push_back(std::uint32_t(j));
    }
    expected += row.size();
    const std::vector<std::uint32_t> got(list.other.begin() + list.start[i], list.other.begin() + list.start[i + 1]);
    INFO("row " << i);
    REQUIRE(got == row);
  }
  REQUIRE(list.size() == expected);
}

}  // namespace

TEST_CASE("the half-stencil pair list holds every pair within reach, once, rows ascending", "[neighbours]") {
  const Box domain{{0, 0, 0}, {0.1, 0.08, 0.06}};
  ListScratch scratch;
  SECTION("cells of the largest reach") {
    const Particles p = scatter(1500, domain, 0.002, 0.006, 1);
    check_against_all_pairs(p, domain, 2 * 0.006 + 0.001, 0.001, scratch);
  }
  SECTION("thin grids: one and two cells along an axis") {
    const Box flat{{0, 0, 0}, {0.1, 0.02, 0.01}};
    const Particles p = scatter(600, flat, 0.002, 0.004, 2);
    check_against_all_pairs(p, flat, 2 * 0.004 + 0.002, 0.002, scratch);
  }
  SECTION("small spheres in cells sized for large ones pass over far cells, none with a partner") {
    const Particles p = scatter(2500, domain, 0.0005, 0.006, 5);
    check_against_all_pairs(p, domain, 2 * 0.006 + 0.001, 0.001, scratch);
    check_against_all_pairs(p, domain, 0.03, 0.001, scratch);  // cells wider than the largest reach
  }
  SECTION("more particles than one chunk of rows, many per cell") {
    const Particles p = scatter(3000, domain, 0.003, 0.003, 3);
    check_against_all_pairs(p, domain, 2 * 0.003 + 0.0005, 0.0005, scratch);
    // the same scratch again, left by a larger build: nothing of it may leak into the next
    const Particles q = scatter(2200, domain, 0.002, 0.005, 4);
    check_against_all_pairs(q, domain, 2 * 0.005 + 0.0005, 0.0005, scratch);
  }
}

TEST_CASE("tile_order puts each column of cells layer by layer, column after column", "[neighbours]") {
  const Box domain{{0, 0, 0}, {0.2, 0.1, 0.05}};
  const CellGrid grid = CellGrid::make(domain, 0.01);  // 20 x 10 x 5 cells: columns of 8 x 8, cut at the edges
  const Particles p = scatter(4000, domain, 0.001, 0.001, 5);
  const std::vector<std::uint32_t> order = tile_order(grid, p.x);
  REQUIRE(order.size() == p.size());
  std::vector<int> seen(p.size(), 0);
  for (std::uint32_t i : order) seen.at(i) += 1;
  REQUIRE(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(p.size()));  // a permutation
  // The key of each particle by the rule, computed here from the cell
  // coordinates: (column y, column x, z, y, x, index) must ascend along the order.
  auto key = [&](std::uint32_t i) {
    int cx, cy, cz;
    grid.coords(p.x[i], cx, cy, cz);
    return std::array<int, 6>{cy / kTile, cx / kTile, cz, cy % kTile, cx % kTile, int(i)};
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    INFO("position " << k);
    REQUIRE(key(order[k - 1]) < key(order[k]));
  }
}
