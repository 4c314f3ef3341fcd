// The built-in scenes: the .toml files of scenes/builtin/ (or of the folder
// named by TINYDEM_SCENES), looked up by name.
#pragma once
#include <string>
#include <vector>

namespace tinydem {

// The folder of the built-in scene files.
std::string builtin_scenes_dir();
// The built-in scene names, sorted ("funnel", "heap", ...).
std::vector<std::string> builtin_scenes();
// The first comment line of a built-in scene file: its one-line description.
std::string builtin_scene_summary(const std::string& name);
// A scene given by path, or the name of a built-in scene ("hourglass").
// Throws InputError naming the built-in scenes when it is neither.
std::string resolve_scene(const std::string& name_or_path);

}  // namespace tinydem
