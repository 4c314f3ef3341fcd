// Restart files: the full state of a run at a frame (World state with its
// contact springs, spawner state), written after the frame's other files so
// that `tinydem run SCENE --resume DIR` continues bit for bit from the last
// complete frame. Binary, for this build only: the header carries a
// fingerprint of the scene and its overrides, checked on resume.
#pragma once
#include <cstdint>
#include <string>

#include "scenes/run/simulation.hpp"

namespace tinydem {

// FNV-1a over the scene file's bytes and the --set overrides.
std::uint64_t scene_fingerprint(const std::string& scene_file, const std::vector<std::string>& overrides);

// The restart file's bytes for sim at a frame.
std::string encode_restart(const Simulation& sim, int frame, std::uint64_t fingerprint);
// Written atomically. Throws std::runtime_error naming the path on failure.
void write_restart(const std::string& path, const std::string& bytes);

// Restores sim (built from the same scene) and returns the frame the file
// was written at. Throws InputError naming the file when it is missing,
// malformed, truncated, or from another scene.
int read_restart(const std::string& path, Simulation& sim, std::uint64_t fingerprint);

}  // namespace tinydem
