// `tinydem scenes`: the built-in scenes, one line each (the first comment line
// of each file).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "scenes/cli/commands.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"

namespace tinydem {

Command add_scenes(CLI::App& app) {
  app.add_subcommand("scenes", "list the built-in scenes (tinydem run NAME runs one)");
  return [] {
    for (const std::string& name : builtin_scenes())
      std::printf("%-14s %s\n", name.c_str(), builtin_scene_summary(name).c_str());
    return 0;
  };
}

}  // namespace tinydem
