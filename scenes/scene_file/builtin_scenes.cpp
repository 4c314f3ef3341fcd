#include "scenes/scene_file/builtin_scenes.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

namespace fs = std::filesystem;

std::string builtin_scenes_dir() {
  if (const char* env = std::getenv("TINYDEM_SCENES")) return env;
  return (fs::path(TINYDEM_SOURCE_DIR) / "scenes" / "builtin").string();
}

std::vector<std::string> builtin_scenes() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(builtin_scenes_dir(), ec))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string builtin_scene_summary(const std::string& name) {
  std::ifstream in(fs::path(builtin_scenes_dir()) / (name + ".toml"));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#", 0) == 0) {
      const std::size_t start = line.find_first_not_of("# ");
      return start == std::string::npos ? std::string() : line.substr(start);
    }
  return {};
}

std::string resolve_scene(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  // A FIFO or a device is refused as read_scene would, not taken for a name.
  if (fs::exists(name_or_path, ec) && !fs::is_directory(name_or_path, ec))
    if (const std::string why = input_file_problem(name_or_path); !why.empty())
      throw InputError(name_or_path + ": " + why);
  const fs::path builtin = fs::path(builtin_scenes_dir()) / (name_or_path + ".toml");
  if (name_or_path.find('/') == std::string::npos && fs::exists(builtin)) return builtin.string();
  std::string known;
  for (const std::string& n : builtin_scenes()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(name_or_path + ": no such scene file, and not a built-in scene (built-in: " + known + ")");
}

}  // namespace tinydem
