// ParaView output: VTK XML PolyData frames of the particles and a .pvd
// collection that lists them by time. Both are written atomically.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "scenes/files/particle_table.hpp"

namespace tinydem {

// One vertex per particle at its position, with point data "radius" (1
// component), "velocity" (3), "angular_velocity" (3) and "orientation" (4:
// w x y z, the order ParaView's quaternion glyph orientation expects), in
// ASCII with round-trip precision. Throws std::runtime_error naming the path.
void write_particles_vtp(const std::string& path, const ParticleTable& rows);

// A collection of (time, file) frames; file names are written as given, so
// make them relative to the directory of the .pvd file.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace tinydem
