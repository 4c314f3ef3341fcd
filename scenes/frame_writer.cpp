#include "frame_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <regex>

#include "atomic_file.hpp"
#include "vtk_writer.hpp"

namespace tinydem {

FrameWriter::FrameWriter(std::string dir, bool vtk) : dir_(std::move(dir)), vtk_(vtk) {
  static const std::regex ours(R"((particles\d{6}\.(csv|vtp)|frame\d{6}\.png|particles\.pvd|energy\.csv))");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec))
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), ours))
      std::filesystem::remove(entry.path(), ec);
}

std::string FrameWriter::frame_name(const char* stem, int frame, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%06d.%s", stem, frame, ext);
  return name;
}

void FrameWriter::write(int frame, const Simulation& sim) {
  const World& w = sim.world();
  const ParticleTable rows = sim.table();
  write_particles_csv(dir_ + "/" + frame_name("particles", frame, "csv"), rows);
  if (vtk_) {
    const std::string vtp = frame_name("particles", frame, "vtp");
    write_particles_vtp(dir_ + "/" + vtp, rows);
    vtk_frames_.emplace_back(w.time(), vtp);
    write_pvd(dir_ + "/particles.pvd", vtk_frames_);
  }
  const Energies e = w.energies();
  char line[512];
  std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%zu,%zu,%.17g,%zu\n", w.time(), e.kinetic,
                e.rotational, e.potential, e.elastic, e.particles, e.contacts, e.max_overlap_ratio, w.removed());
  energy_rows_ += line;
  write_file_atomically(dir_ + "/energy.csv", [&](std::FILE* f) {
    put(f, "time,kinetic,rotational,potential,elastic,particles,contacts,max_overlap_ratio,removed\n");
    put(f, "%s", energy_rows_.c_str());
  });
}

}  // namespace tinydem
