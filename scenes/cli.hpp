// The tinydem command line: one function per subcommand, each in cli_<name>.cpp.
// They take the words after the subcommand and return the exit code; bad
// input throws InputError (exit 2 in main).
#pragma once
#include <string>
#include <vector>

namespace tinydem {

using Args = std::vector<std::string>;

int cli_run(const Args& args);
int cli_scenes(const Args& args);
int cli_render(const Args& args);   // cli_render.cpp: PNG frames again from a run's CSV frames
int cli_compare(const Args& args);  // cli_compare.cpp: image regression of two PNG files
int cli_movie(const Args& args);    // cli_movie.cpp: an MP4 of PNG frames, with ffmpeg
int cli_check_mesh(const Args& args);  // cli_check_mesh.cpp: the mesh checks on one mesh file
int cli_study(const Args& args);    // cli_study.cpp: the accuracy-versus-cost study (docs/accuracy.md)

// A scene given by path, or the name of a built-in scene ("hourglass").
std::string resolve_scene(const std::string& name_or_path);
// The built-in scene files, sorted by name.
std::vector<std::string> builtin_scenes();

}  // namespace tinydem
