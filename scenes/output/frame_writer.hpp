// Frame sinks of a run: DIR/particles%06d.csv, DIR/energy.csv and, with
// --vtk, DIR/particles%06d.vtp and DIR/particles.pvd. Every file is written
// atomically, so an interrupted run leaves only complete frames.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "scenes/run/simulation.hpp"

namespace tinydem {

class FrameWriter {
 public:
  // Removes the frames an earlier run left in dir (only files of the names
  // this writer and the renderer produce), so that two runs never mix.
  FrameWriter(std::string dir, bool vtk, bool resume = false);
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
