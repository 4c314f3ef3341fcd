// Inside the mesh file readers (mesh_file.cpp dispatches by extension to
// OFF and STL there, OBJ in mesh_obj.cpp, PLY in mesh_ply.cpp): the helpers
// they share. Each reader takes the whole file and throws one-line InputErrors.
#pragma once
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <vector>

#include "solver/mesh.hpp"
#include "input_error.hpp"

namespace tinydem::mesh_io {

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

[[noreturn]] inline void fail(const std::string& path, int line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

// Whole-token parses: "1.5x" or "" are not numbers.
inline bool parse_double(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

inline bool parse_integer(const std::string& token, long long& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end == token.c_str() + token.size();
}

// Tolerance 1e-6 relative to the size of the quad (its longer diagonal).
inline bool is_parallelogram(const Element& e) {
  const double size = std::max(norm(e.v[2] - e.v[0]), norm(e.v[3] - e.v[1]));
  return norm(e.v[0] + e.v[2] - e.v[1] - e.v[3]) <= 1e-6 * size;
}

// Wavefront OBJ: v, f (3 or 4 vertices), l (polylines: segments), p (points).
std::vector<Element> read_obj(const std::string& path, const std::string& data, double radius, int group);
// PLY (ascii, binary_little_endian, binary_big_endian): vertex x y z, face
// vertex_indices (or vertex_index) lists of 3 or 4.
std::vector<Element> read_ply(const std::string& path, const std::string& data, double radius, int group);

}  // namespace tinydem::mesh_io
