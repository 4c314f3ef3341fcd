// `tinydem check-mesh FILE [--radius R] [--particle-radius r] [--travel d]`:
// the checks a run makes of its meshes (scenes/mesh/check.hpp), on one mesh file.
// Prints counts, bounds, closed or open and the problems with face indices;
// exits 1 when the mesh has errors, 0 otherwise (warnings included).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

namespace tinydem {

namespace {

double parse_length(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) || v < 0)
    throw InputError(flag + ": expected a length in m, a finite number >= 0, got '" + text + "'");
  return v;
}

}  // namespace

int cli_check_mesh(const Args& args) {
  std::vector<std::string> files;
  double radius = 0;
  MeshCheckOptions options;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw InputError(a + ": expected a value after it");
      return args[++k];
    };
    if (a == "--radius") radius = parse_length(a, value());
    else if (a == "--particle-radius") options.particle_radius_min = parse_length(a, value());
    else if (a == "--travel") options.step_travel = parse_length(a, value());
    else if (!a.empty() && a[0] == '-') throw InputError("check-mesh: unknown option '" + a + "'");
    else files.push_back(a);
  }
  if (files.size() != 1)
    throw InputError("check-mesh: expected one mesh file (.off, .stl, .obj or .ply), got " +
                     std::to_string(files.size()));
  const std::vector<Element> elements = read_mesh_file(files[0], radius, {}, 0);
  const MeshReport report = check_mesh(elements, 1, options);
  std::fputs(format_report(report, files[0]).c_str(), stdout);
  return report.errors.empty() ? 0 : 1;
}

}  // namespace tinydem
