// Everything a World needs to continue exactly where it was: particles in
// their current order, neighbour lists with their springs, the mesh, and the
// counters that decide when lists are rebuilt and particles reordered. What
// can be derived (cells, bins, force blocks) is rebuilt on restore. Writing
// it to a file is the caller's business (scenes/restart_file.*).
#pragma once
#include <cstdint>
#include <vector>

#include "solver/mesh.hpp"
#include "solver/pair_list.hpp"
#include "solver/particles.hpp"

namespace tinydem {

struct WorldState {
  Particles particles;            // f and t are not part of the state
  PairList pairs, mesh_pairs;
  std::vector<Vec3> x_built;
  Mesh mesh;
  std::vector<Element> mesh_built;
  double time = 0, dt = 0, skin = 0, binned_r_max = 0, max_speed = 0, moved = 0;
  std::int64_t step_count = 0, rebuilds = 0, last_sort = 0, tunnelling_steps = 0;
  std::uint64_t removed = 0, removed_nonfinite = 0;
  std::uint32_t next_id = 0;
  bool need_rebuild = true, mesh_dirty = true;
};

}  // namespace tinydem
