// ParaView output: VTK XML PolyData frames of the particles and of the
// walls, and .pvd collections that list them by time. All are written
// atomically.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "solver/mesh.hpp"
#include "scenes/files/particle_table.hpp"

namespace tinydem {

// One vertex per particle at its position, with point data "id", "radius"
// (1 component), "velocity" (3), "angular_velocity" (3), "orientation" (4:
// w x y z, the order ParaView's quaternion glyph orientation expects) and
// "species" and "material" (1 each, integers: the particle's kind and its index
// into the scene's materials), in ASCII with round-trip precision. Throws
// std::runtime_error naming the path.
void write_particles_vtp(const std::string& path, const ParticleTable& rows);

// The walls: the elements of the mesh's active groups (a removed group is
// left out) as VTK XML PolyData, in ASCII with round-trip precision. Each
// element has its own vertices as points; points are Verts cells, segments
// Lines, triangles and rectangles Polys (in that order, as VTK orders
// cells), with cell data "element" (the index in mesh.elements, as the
// element column of contacts%06d.csv), "group" (the index of its mesh
// group) and "radius" (m). The text, so that a writer can compare it with a
// file written before.
std::string mesh_vtp(const Mesh& mesh);

// One data set of a .pvd collection: `file` at `time`, as block `part`
// named `name` (the data sets of one time make a multiblock in ParaView).
struct PvdDataSet {
  double time = 0;
  int part = 0;
  std::string name, file;
};
void write_pvd_datasets(const std::string& path, const std::vector<PvdDataSet>& datasets);

// A collection of (time, file) frames; file names are written as given, so
// make them relative to the directory of the .pvd file.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace tinydem
