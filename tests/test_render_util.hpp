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

}  // namespace render_test
