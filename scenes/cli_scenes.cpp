// `tinydem scenes`: the built-in scenes, one line each (the first comment line
// of each file), and where built-in names are looked up.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli.hpp"
#include "input_error.hpp"

namespace tinydem {

namespace fs = std::filesystem;

namespace {
fs::path scenes_dir() {
  if (const char* env = std::getenv("TINYDEM_SCENES")) return env;
  return fs::path(TINYDEM_SOURCE_DIR) / "scenes";
}
}  // namespace

std::vector<std::string> builtin_scenes() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scenes_dir(), ec))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_scene(const std::string& name_or_path) {
  if (fs::is_regular_file(name_or_path)) return name_or_path;
  const fs::path builtin = scenes_dir() / (name_or_path + ".toml");
  if (name_or_path.find('/') == std::string::npos && fs::exists(builtin)) return builtin.string();
  std::string known;
  for (const std::string& n : builtin_scenes()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(name_or_path + ": no such scene file, and not a built-in scene (built-in: " + known + ")");
}

int cli_scenes(const Args& args) {
  if (!args.empty()) throw InputError("scenes: unexpected argument '" + args[0] + "'");
  for (const std::string& name : builtin_scenes()) {
    std::ifstream in(scenes_dir() / (name + ".toml"));
    std::string line, summary;
    while (std::getline(in, line))
      if (line.rfind("#", 0) == 0) {
        summary = line.substr(line.find_first_not_of("# "));
        break;
      }
    std::printf("%-14s %s\n", name.c_str(), summary.c_str());
  }
  return 0;
}

}  // namespace tinydem
