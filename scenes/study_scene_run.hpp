// One run of a scene for the study, in process: the run of `tinydem run`
// (its measures sampled at every frame and every interval, as cli_run.cpp
// does) without writing frames or files; the measures' summary in memory.
#pragma once
#include <map>
#include <string>

#include "scene.hpp"
#include "simulation.hpp"
#include "study_progress.hpp"

namespace tinydem::study {

// quantity -> value of the scene's summary.csv ("rate", "angle", "travel_time_3", ...).
using Summary = std::map<std::string, double>;

// Runs the scene to its end and calls `done` with the final state and the summary.
void run_scene(const Scene& scene, const Progress& progress,
               const std::function<void(const Simulation&, const Summary&)>& done);

}  // namespace tinydem::study
