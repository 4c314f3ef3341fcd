// Study rows on scene files: a scene (file or built-in name), --set
// overrides, and named outcomes measured at the end of the run (from the
// final state or from the scene's own [[measure]] summary). The table is
// scene_rows() in study_scene_rows.cpp; the sweep that runs it is in
// study_sweep_scenes.cpp.
#pragma once
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "solver/vec3.hpp"
#include "simulation.hpp"
#include "study_scene_run.hpp"

namespace tinydem::study {

struct SceneOutcome {
  std::string name;  // with its unit, e.g. "bed height at the centre (m)"
  std::function<double(const Simulation&, const Summary&)> measure;
};

struct SceneRow {
  std::string sweep;                    // "effects", "stiffness", "orifice", "dt": the table it belongs to
  std::string scene;                    // scene file or built-in scene name
  std::string label;                    // what the row changes, e.g. "- rolling"
  std::vector<std::string> overrides;   // --set texts, "section.key=value"
  std::vector<SceneOutcome> outcomes;
  bool quick = false;                   // also run by `tinydem study --quick`
  bool scene_quick = false;             // read with the scene's [quick] table (as `tinydem run NAME --quick`)
  double param = NAN;                   // the value the sweep varies (E in Pa, D in m, dt in s), for plots
  bool reference = false;               // the row the others of its sweep and scene are compared with (else the first)
};

const std::vector<SceneRow>& scene_rows();

// The TOML array of run.effects for a set: ["rotation", "sliding"] (mesh left
// out: it is on whenever a scene has mesh elements).
std::string effects_toml(unsigned effects);

// Outcome helpers for the rows.
SceneOutcome packing_fraction_in(const Box& region);
SceneOutcome bed_height_near(double x, double y, double radius);  // highest z + R of beads within radius of (x, y)
SceneOutcome largest_overlap();
SceneOutcome kinetic_energy();
SceneOutcome summary_value(const std::string& quantity, const std::string& name);  // NaN when the run has none
SceneOutcome mean_travel_time();  // the mean of the travel_time_<id> of the particles that arrived (NaN: none did)

}  // namespace tinydem::study
