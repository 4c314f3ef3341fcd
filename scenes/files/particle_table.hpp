// Particle state as it is stored in CSV frames and read back by
// `particles_file`: columns id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material
// (q0 scalar; id the particle's stable id; species a whole number 0..255;
// material a whole number 0..kMaxMaterials-1, the index of the particle's
// material among the scene's materials). Files without the material column
// (material 0), without the species column (species 0) and without the id
// column (the formats before them) read too.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

struct ParticleRow {
  std::int64_t id = -1;  // the particle's stable id; -1: not known (a file without ids)
  Vec3 x;
  double R = 0;
  Vec3 v;
  Quat q;
  Vec3 w;
  std::uint32_t species = 0;  // 0..255: the particle's kind, kept for the whole run (colours by species)
  std::uint32_t material = 0;  // 0..kMaxMaterials-1: index into the scene's materials, kept for the whole run
};

using ParticleTable = std::vector<ParticleRow>;

// The header line of the format, without a newline, and those of files
// without the material column, without the species column and without the
// id column (read, never written).
extern const char* const kParticleCsvHeader;
extern const char* const kParticleCsvHeaderWithoutMaterial;
extern const char* const kParticleCsvHeaderWithoutSpecies;
extern const char* const kParticleCsvHeaderWithoutId;

// The largest species a particle may have.
constexpr std::uint32_t kMaxSpecies = 255;

// Reads a CSV frame; throws InputError naming the file and line on any
// malformed row, wrong column count, non-finite value, radius <= 0, a
// species that is not a whole number in 0..255, a material that is not a
// whole number in 0..kMaxMaterials-1 (solver/material.hpp), or a quaternion
// that is not of unit length (to 1e-6; it is then normalised).
ParticleTable read_particles_csv(const std::string& path);

// Writes the table with full round-trip precision (%.17g) to path, through a
// temporary file renamed into place, so that a reader never sees half a file.
// Throws std::runtime_error naming the path when the file cannot be written.
void write_particles_csv(const std::string& path, const ParticleTable& rows);

}  // namespace tinydem
