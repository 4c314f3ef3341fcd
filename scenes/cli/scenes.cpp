// `tinydem scenes`: the built-in scenes, one line each (the first comment line
// of each file).
#include <cstdio>

#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"

namespace tinydem {

int cli_scenes(const Args& args) {
  if (!args.empty()) throw InputError("scenes: unexpected argument '" + args[0] + "'");
  for (const std::string& name : builtin_scenes())
    std::printf("%-14s %s\n", name.c_str(), builtin_scene_summary(name).c_str());
  return 0;
}

}  // namespace tinydem
