// `tinydem check-mesh FILE [--radius R] [--particle-radius r] [--travel d]`:
// the checks a run makes of its meshes (scenes/mesh/check.hpp), on one mesh file.
// Prints counts, bounds, closed or open and the problems with face indices;
// exits 1 when the mesh has errors, 0 otherwise (warnings included).
#include <cstdio>

#include "scenes/cli/commands.hpp"
#include "scenes/cli/options.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

namespace tinydem {

namespace {

struct CheckMeshArgs {
  std::vector<std::string> files;  // one: more is an error that names the count
  double radius = 0;
  MeshCheckOptions options;
};

int check_mesh_file(const CheckMeshArgs& a) {
  const std::vector<Element> elements = read_mesh_file(a.files[0], a.radius, {}, 0);
  const MeshReport report = check_mesh(elements, 1, a.options);
  std::fputs(format_report(report, a.files[0]).c_str(), stdout);
  return report.errors.empty() ? 0 : 1;
}

}  // namespace

Command add_check_mesh(CLI::App& app) {
  auto a = std::make_shared<CheckMeshArgs>();
  CLI::App* cmd =
      app.add_subcommand("check-mesh", "the checks a run makes of its meshes, on one mesh file; exit 1 on errors");
  cmd->add_option("FILE", a->files, "an OFF, STL, OBJ or PLY mesh file");
  add_length(*cmd, "--radius", a->radius, "the elements' radius in m (default 0)")->option_text("R");
  add_length(*cmd, "--particle-radius", a->options.particle_radius_min, "the smallest particle radius in m")
      ->option_text("r");
  add_length(*cmd, "--travel", a->options.step_travel, "the largest travel in one step in m")->option_text("d");
  cmd->callback([a] {
    if (a->files.size() != 1)
      throw InputError("expected one mesh file (.off, .stl, .obj or .ply), got " + std::to_string(a->files.size()));
  });
  return [a] { return check_mesh_file(*a); };
}

}  // namespace tinydem
