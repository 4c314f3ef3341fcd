// Restart files: the full state of a run at a frame (World state with its
// contact springs, spawner state, each particle's species and material),
// written after the frame's other files so that
// `tinydem run SCENE --resume DIR` continues bit for bit from the last
// complete frame. Binary, for this build only: the header carries a
// fingerprint of the scene and its overrides, checked on resume.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenes/run/simulation.hpp"

namespace tinydem {

// FNV-1a over the scene file's bytes and the --set overrides.
std::uint64_t scene_fingerprint(const std::string& scene_file, const std::vector<std::string>& overrides);

// What the run writes besides the state, recorded in the restart file: a
// resume must write the same (pictures for the resumed frames only would be
// a directory of two runs), and a new run into the directory removes the
// files listed.
struct RestartRun {
  bool pictures = true;            // DIR/frame%06d.png (not --no-render)
  std::array<int, 2> size{0, 0};   // --size; 0: the scene's render.size
  bool vtk = false;                // --vtk
  std::vector<std::string> files;  // the run's files of names of the scene (the measures' CSVs)
};

// The restart file's bytes for sim at a frame.
std::string encode_restart(const Simulation& sim, int frame, std::uint64_t fingerprint, const RestartRun& run);
// Written atomically. Throws std::runtime_error naming the path on failure.
void write_restart(const std::string& path, const std::string& bytes);

// What the restart file at path records of its run; nothing when it is not
// a whole restart file of this version (read_restart says what is wrong).
std::optional<RestartRun> read_restart_run(const std::string& path);

// Restores sim (built from the same scene) and returns the frame the file
// was written at. Throws InputError naming the file when it is missing,
// malformed, truncated, or from another scene.
int read_restart(const std::string& path, Simulation& sim, std::uint64_t fingerprint);

}  // namespace tinydem
