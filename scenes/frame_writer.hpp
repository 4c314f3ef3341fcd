// Frame sinks of a run: DIR/particles%06d.csv, DIR/energy.csv and, with
// --vtk, DIR/particles%06d.vtp and DIR/particles.pvd. Every file is written
// atomically, so an interrupted run leaves only complete frames.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "simulation.hpp"

namespace tinydem {

class FrameWriter {
 public:
  FrameWriter(std::string dir, bool vtk) : dir_(std::move(dir)), vtk_(vtk) {}
  void write(int frame, const Simulation& sim);
  static std::string frame_name(const char* stem, int frame, const char* ext);

 private:
  std::string dir_;
  bool vtk_;
  std::string energy_rows_;
  std::vector<std::pair<double, std::string>> vtk_frames_;
};

}  // namespace tinydem
