// Frame sinks of a run: DIR/particles%06d.csv, DIR/energy.csv and, with
// --vtk, DIR/particles%06d.vtp and DIR/particles.pvd; with [output]
// contacts = true, DIR/contacts%06d.csv (and .vtp with --vtk). Every file is written
// atomically, so an interrupted run leaves only complete frames.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "scenes/run/simulation.hpp"

namespace tinydem {

class FrameWriter {
 public:
  // Writes into dir as it is: the run clears an earlier run's files first
  // (RunDirectory::clear_earlier_run, scenes/files/run_directory.hpp).
  FrameWriter(std::string dir, bool vtk);
  // Continuing a run from frame: takes energy.csv's rows up to that frame
  // (and the .pvd list) as the earlier run wrote them.
  void resume(int frame);
  void write(int frame, const Simulation& sim);
  static std::string frame_name(const char* stem, int frame, const char* ext);

 private:
  std::string dir_;
  bool vtk_;
  std::string energy_rows_;
  std::vector<std::pair<double, std::string>> vtk_frames_;
};

}  // namespace tinydem
