// A scene as plain data: what a scene file says, validated, in SI units.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "../solver/material.hpp"
#include "../solver/mesh.hpp"
#include "particle_table.hpp"

namespace tinydem {

// Random polydisperse insertion without overlap, like pouring.
struct SpawnSpec {
  Box box;
  int count = 0;
  double r_min = 0, r_max = 0;   // radii uniform in [r_min, r_max]
  Vec3 velocity;
  int rate = 100;                // insertion attempts per step
  std::uint64_t seed = 1;
};

struct Scene {
  std::string file;   // path of the scene file as given
  std::string name;   // file name without directory and extension

  // [run]
  double duration = 0;     // s
  int frames = 0;          // frames after frame 0
  double dt = 0;           // s; 0 = the spec's reference step
  Vec3 gravity{0, 0, -9.81};
  unsigned effects = 0;    // Effect bits as named in the file (mesh added when there are elements)
  Box domain;
  double skin = 0;         // neighbour-list skin, m; 0 = the default (a fraction of the smallest radius)

  Material material;       // [material]
  Material wall;           // [wall_material]; young = infinity when omitted (rigid)

  ParticleTable particles;  // [[particle]] entries, then the particles_file rows
  std::vector<SpawnSpec> spawns;
  Mesh mesh;                // all [[mesh]] entries; one group per entry
  std::vector<std::string> group_names;  // per mesh group: its `group` key, or "mesh<k>"
};

// Reads and validates a scene file. overrides are "section.key=value" strings
// (the command line's --set) applied before validation; value is TOML.
// Throws InputError with a one-line message naming the file and the line or key.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Reads an OFF or STL mesh (by extension, case-insensitive) into elements
// with the given radius; OFF faces may have 1-4 vertices and an optional
// trailing integer that indexes radii. Throws InputError naming file and line.
std::vector<Element> read_mesh_file(const std::string& path, double radius, const std::vector<double>& radii,
                                    int group);

}  // namespace tinydem
