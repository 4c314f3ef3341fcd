// Study rows on scene files: a scene (file or built-in name), --set
// overrides, and named outcomes measured on the world at the end of the run.
// The table itself is scene_rows() in study_scene_rows.cpp: add a row there
// when a scene lands (heap angle, hourglass discharge rate, ...).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "../solver/vec3.hpp"
#include "simulation.hpp"

namespace tinydem::study {

struct SceneOutcome {
  std::string name;  // with its unit, e.g. "bed height at the centre (m)"
  std::function<double(const Simulation&)> measure;
};

struct SceneRow {
  std::string sweep;                    // the table it belongs beside: "effects", "stiffness", "dt", ...
  std::string scene;                    // scene file or built-in scene name
  std::string label;                    // what the row changes, e.g. "- rolling"
  std::vector<std::string> overrides;   // --set texts, "section.key=value"
  std::vector<SceneOutcome> outcomes;
  bool quick = false;                   // also run by --quick
};

const std::vector<SceneRow>& scene_rows();

// Outcome helpers for the rows.
SceneOutcome packing_fraction_in(const Box& region);
SceneOutcome bed_height_near(double x, double y, double radius);  // highest z + R of beads within radius of (x, y)
SceneOutcome largest_overlap();
SceneOutcome kinetic_energy();

}  // namespace tinydem::study
