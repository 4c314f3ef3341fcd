// The tinydem command line: one function per subcommand, each in scenes/cli/<name>.cpp.
// They take the words after the subcommand and return the exit code; bad
// input throws InputError (exit 2 in main).
#pragma once
#include <string>
#include <vector>

namespace tinydem {

using Args = std::vector<std::string>;

int cli_run(const Args& args);
int cli_scenes(const Args& args);
int cli_render(const Args& args);   // scenes/cli/render.cpp: PNG frames again from a run's CSV frames
int cli_compare(const Args& args);  // scenes/cli/compare.cpp: image regression of two PNG files
int cli_movie(const Args& args);    // scenes/cli/movie.cpp: an MP4 of PNG frames, with ffmpeg
int cli_check_mesh(const Args& args);  // scenes/cli/check_mesh.cpp: the mesh checks on one mesh file
int cli_study(const Args& args);    // scenes/cli/study.cpp: the accuracy-versus-cost study (docs/accuracy.md)

}  // namespace tinydem
