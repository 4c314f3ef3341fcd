#include "scenes/output/frame_writer.hpp"

#include <cstdio>
#include <cstdlib>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/output/contacts_file.hpp"
#include "scenes/output/vtk_writer.hpp"

namespace tinydem {

FrameWriter::FrameWriter(std::string dir, bool vtk) : dir_(std::move(dir)), vtk_(vtk) {}

void FrameWriter::resume(int frame) {
  const std::string path = dir_ + "/energy.csv";
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& e) {
    throw InputError(std::string(e.what()) + " (needed to resume)");
  }
  std::size_t at = text.find('\n');  // past the header
  energy_rows_.clear();
  vtk_frames_.clear();
  for (int k = 0; k <= frame; ++k) {
    const std::size_t end = at == std::string::npos ? at : text.find('\n', at + 1);
    if (at == std::string::npos || end == std::string::npos)
      throw InputError(path + ": has fewer rows than the restart file's frame " + std::to_string(frame));
    const std::string row = text.substr(at + 1, end - at);
    energy_rows_ += row;
    if (vtk_) vtk_frames_.emplace_back(std::strtod(row.c_str(), nullptr), frame_name("particles", k, "vtp"));
    at = end;
  }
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
  if (sim.scene().output_contacts) {  // [output] contacts = true
    const std::vector<ContactReport> contacts = w.contacts();
    write_contacts_csv(dir_ + "/" + frame_name("contacts", frame, "csv"), contacts);
    if (vtk_) write_contacts_vtp(dir_ + "/" + frame_name("contacts", frame, "vtp"), contacts, rows);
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
