// The one loop every run goes through (`tinydem run`, the study's scene rows,
// the tests): from a frame to the scene's last, the steps in chunks, the
// measures sampled at every frame and at their own interval, and each frame
// handed to the caller's sinks. The loop writes nothing itself.
#pragma once
#include <cstdint>
#include <functional>

#include "scenes/run/measure.hpp"
#include "scenes/run/simulation.hpp"

namespace tinydem {

struct RunHooks {
  // Called at each frame from the first one written on, after the measures
  // have sampled it: the frame sinks (CSV, VTK, pictures, restart).
  std::function<void(int frame)> frame;
  // Called after every chunk of steps and after every frame: progress,
  // warnings, the interrupt. Returning false stops the run there.
  std::function<bool()> keep_going;
  // Steps between two calls of keep_going at most.
  std::int64_t chunk = 200;
};

enum class RunEnd { finished, stopped };

// Runs from frame `first` (already written when `first_written`, as after a
// resume) to the scene's last frame.
RunEnd run_frames(Simulation& sim, Measurements& measures, int first, bool first_written, const RunHooks& hooks);

}  // namespace tinydem
