// libFuzzer target: the mesh checks (check_mesh, format_report) on whatever
// the OFF reader accepts, in up to three groups, with size checks on. They
// must not crash or hang on any finite mesh, count every element once and
// name only elements that exist.
#include <stdexcept>
#include <vector>

#include "fuzz_common.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tinydem;
  static const std::string path = fuzz::input_path("mesh.off");
  fuzz::write_input(path, data, size);
  std::vector<Element> elements;
  try {
    elements = read_mesh_file(path, 0.001, {0.0, 0.002, 0.01}, 0);
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (std::size_t k = 0; k < elements.size(); ++k) elements[k].group = static_cast<int>(k % 3);
  const MeshReport r = check_mesh(elements, 3, {0.001, 0.005});
  fuzz::require(r.points + r.segments + r.triangles + r.rectangles == elements.size(), "element counts do not add up");
  for (const auto* list : {&r.errors, &r.warnings})
    for (const MeshProblem& p : *list)
      fuzz::require(p.element < elements.size() && p.other < elements.size(), "a problem names a missing element");
  fuzz::require(!format_report(r, path).empty(), "an empty report");
  return 0;
}
