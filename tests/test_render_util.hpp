// Helpers of the rendering tests: temporary directories, files, and the
// tinydem executable run as a child process with a chosen environment.
#pragma once
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "child_process.hpp"
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace render_test {

namespace fs = std::filesystem;

using namespace tinydem_test;

inline std::string frame_name(const char* stem, int k, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%06d.%s", stem, k, ext);
  return name;
}

// The numbers k of the files stem%06d.ext in dir.
inline std::set<int> numbers_of(const fs::path& dir, const std::string& stem, const std::string& ext) {
  std::set<int> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() == stem.size() + 6 + 1 + ext.size() && name.rfind(stem, 0) == 0 &&
        name.substr(stem.size() + 6) == "." + ext)
      out.insert(std::stoi(name.substr(stem.size(), 6)));
  }
  return out;
}

// The frames of `run` and `again` that are not the same bytes; both must hold the same frames.
inline std::vector<int> differing_frames(const fs::path& run, const fs::path& again) {
  const std::set<int> frames = numbers_of(run, "frame", "png");
  CHECK(numbers_of(again, "frame", "png") == frames);
  std::vector<int> out;
  for (int k : frames)
    if (slurp(run / frame_name("frame", k, "png")) != slurp(again / frame_name("frame", k, "png"))) out.push_back(k);
  return out;
}

}  // namespace render_test
