// Every geometry builder's output passes the mesh checks, one group per part
// as in a scene (a gate may sit in its glass's neck), at the defaults and at
// coarse and odd parameters; the closed ones are reported closed with the
// orientation the builders document, and a box encloses its volume.
#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scenes/scene_file/builder_args.hpp"
#include "scenes/builders/builders.hpp"
#include "scenes/mesh/check.hpp"

using namespace tinydem;

namespace {

// The builder's parts as groups 0, 1, ... of one mesh, then checked.
MeshReport check_built(const std::string& builder, const std::string& keys, std::vector<std::string>& names) {
  const toml::table table = toml::parse(keys, std::string("t.toml"));
  const TomlBuilderArgs args(table, "t.toml", "mesh[0]", {"builder", "group"});
  std::vector<Element> all;
  names.clear();
  for (const BuiltPart& p : build(builder, args)) {
    for (Element e : p.elements) {
      e.group = static_cast<int>(names.size());
      all.push_back(e);
    }
    names.push_back(p.name.empty() ? builder : p.name);
  }
  return check_mesh(all, names.size(), {});
}

}  // namespace

TEST_CASE("every builder's output passes the mesh checks", "[mesh_check][builders]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hourglass", ""},
      {"hourglass", "segments = 5\nrings = 3\ndome = 0.9\nneck_radius = 0.039\n"},
      {"hourglass", "segments = 300\nrings = 40\nradius = 0.001\n"},
      {"funnel", "plate_z = -0.05\nlegs = 3\nbin_height = 0.02\n"},
      {"funnel", "segments = 9\nbin_height = 0.05\n"},
      {"silo", ""},
      {"silo", "segments = 3\n"},
      {"revolution", "segments = 6\ncaps = true\nprofile = [[0.02, 0], [0.05, 0.03], [0.01, 0.06], [0.04, 0.09]]\n"},
      {"revolution", "profile = [[0, 0], [0.05, 0.01], [0.05, 0.1], [0.02, 0.12], [0, 0.13]]\n"},
      {"revolution", "segments = 8\nprofile = [[0.1, 0], [0.12, 0], [0.12, 0.02], [0.1, 0.02], [0.1, 0]]\n"},
      {"box", "lo = [0, 0, 0]\nhi = [1, 2, 3]\nopen_top = false\n"},
      {"box", "lo = [-0.1, -0.1, 0]\nhi = [0.1, 0.1, 0.2]\n"},
      {"plate", "tilt = 20\n"},
      {"disc", "segments = 7\naxis = [0, 1, 1]\ntilt = 30\n"},
      {"track", "start = [0, 0, 0.1]\nend = [0.3, 0.1, 0]\nend_stop = true\n"},
      {"bend", "from_angle = 0\nto_angle = 360\ndrop = 0.001\nsegments = 24\n"},
      {"bend", "from_angle = 30\nto_angle = -200\ndrop = -0.05\nsegments = 12\n"},
  };
  for (const auto& [builder, keys] : cases) {
    std::vector<std::string> names;
    const MeshReport r = check_built(builder, keys, names);
    CAPTURE(builder, keys, format_report(r, builder, names));
    CHECK(r.errors.empty());
    CHECK(r.warnings.empty());
  }
}

TEST_CASE("closed builder surfaces are closed, with the documented orientation", "[mesh_check][builders]") {
  std::vector<std::string> names;
  const MeshReport glass = check_built("hourglass", "", names);
  REQUIRE(glass.group.size() == 2);
  CHECK(glass.group[0].closed);
  CHECK(glass.group[0].volume > 0);  // outward normals
  CHECK_FALSE(glass.group[1].closed);  // the gate: a disc

  const MeshReport box = check_built("box", "lo = [0, 0, 0]\nhi = [1, 2, 3]\nopen_top = false\n", names);
  CHECK(box.group[0].closed);
  CHECK(box.group[0].volume == Approx(-6.0).epsilon(1e-12));  // 1 x 2 x 3, normals inward
  const MeshReport open = check_built("box", "lo = [0, 0, 0]\nhi = [1, 2, 3]\n", names);
  CHECK_FALSE(open.group[0].closed);
  CHECK(open.group[0].boundary_edges == 4);  // the rim of the missing top

  const MeshReport torus =
      check_built("revolution", "segments = 8\nprofile = [[0.1, 0], [0.12, 0], [0.12, 0.02], [0.1, 0.02], [0.1, 0]]\n",
                  names);
  CHECK(torus.group[0].closed);
  CHECK(torus.group[0].components == 1);
}
