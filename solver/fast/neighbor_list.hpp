// Building the Verlet lists of solver/pair_list.hpp (docs/physics.md
// section 12) from a cell grid: in fixed chunks of rows, in parallel, into
// storage kept from build to build. The lists are the same whatever the
// thread count.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "solver/fast/cell_grid.hpp"
#include "solver/fast/parallel.hpp"
#include "solver/mesh.hpp"
#include "solver/pair_list.hpp"
#include "solver/particles.hpp"
#include "solver/spring_pool.hpp"

namespace tinydem {

// Working storage of a rebuild, kept from rebuild to rebuild: a long run
// then allocates nothing per rebuild, and takes no kernel fault for fresh
// pages.
struct ListScratch {
  std::vector<std::uint32_t> fill, counts, index, target;
  std::vector<std::uint64_t> keys;  // the sort's (tile_order)
  std::vector<std::vector<std::uint32_t>> rows;                                   // one per chunk of rows
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> foreign;  // one per chunk of rows
  std::size_t bytes() const;
};

// Particles binned into the cells of a grid: cell c holds items [start[c], start[c+1]),
// particle indices ascending.
struct CellBins {
  std::vector<std::uint32_t> start, items;
  std::vector<std::uint32_t> cell_of;  // by build: each point's cell (bins of elements leave it empty)
  void build(const CellGrid& grid, const std::vector<Vec3>& x, ListScratch& scratch);
};

// The half list: j > i with |x_i - x_j| < R_i + R_j + skin.
void build_pair_list(const CellGrid& grid, const CellBins& bins, const Particles& p, double skin, PairList& out,
                     ListScratch& scratch);

// The same with periodic axes (grid.periodic, images of the same axes): the
// pairs whose nearest image is in reach, with that image in out.image.
void build_pair_list_periodic(const CellGrid& grid, const CellBins& bins, const Particles& p, double skin,
                              const PairImages& images, PairList& out, ListScratch& scratch);

// Mesh elements registered in the cells they may touch: an element is listed
// in every cell within reach (its radius + r_max + skin) of it.
void bin_elements(const CellGrid& grid, const Mesh& mesh, double r_max, double skin, CellBins& out);

// Particle-element candidates: elements with dist(x_i, e) < R_i + R_e + skin.
// particle_bins: p.x binned (CellBins::build) on the grid of element_bins.
void build_mesh_list(const CellBins& element_bins, const CellBins& particle_bins, const Particles& p,
                     const Mesh& mesh, double skin, PairList& out, ListScratch& scratch);

// Sets the springs of a mesh list, fresh, kept by pair: those of the
// (particle, element) pairs present in both lists are copied, the others
// are zero. old_index maps a particle's new index to its index in the old
// list (kNoIndex for a new particle). A particle-element pair never turns
// round, so no spring turns sign (as a sphere pair's may: carry_slots).
void carry_history(const PairList& old, PairList& fresh, const std::vector<std::uint32_t>& old_index);

// The same for the sphere pairs of a World, whose springs are in pool
// (solver/spring_pool.hpp): fresh.slot from old.slot, a pair present in
// both lists keeping its entry, the others holding none; a reversed pair
// has its sliding spring negated in the pool.
void carry_slots(const PairList& old, PairList& fresh, const std::vector<std::uint32_t>& old_index,
                 SpringPool& pool);

}  // namespace tinydem
