// One run of a scene for the study, in process: the run loop of `tinydem run`
// (scenes/run/run_loop.hpp) without frame sinks, so no file is written; the
// measures' summary in memory.
#pragma once
#include <map>
#include <string>

#include "scenes/scene_file/scene.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/study/progress.hpp"

namespace tinydem::study {

// quantity -> value of the scene's summary.csv ("rate", "angle", "travel_time_3", ...).
using Summary = std::map<std::string, double>;

// Runs the scene to its end and calls `done` with the final state and the summary.
void run_scene(const Scene& scene, const Progress& progress,
               const std::function<void(const Simulation&, const Summary&)>& done);

}  // namespace tinydem::study
