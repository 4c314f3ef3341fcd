// libFuzzer target: the PLY mesh reader (read_mesh_file on a .ply file, ascii or binary).
#include <stdexcept>
#include <vector>

#include "fuzz_common.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tinydem;
  static const std::string path = fuzz::input_path("mesh.ply");
  fuzz::write_input(path, data, size);
  try {
    const std::vector<Element> elements = read_mesh_file(path, 0.0005, {}, 3);
    fuzz::require(!elements.empty(), "a PLY file with no faces was accepted");
    for (const Element& e : elements) {
      const int n = vertex_count(e.shape);
      fuzz::require(n == 3 || n == 4, "a PLY face that is not a triangle or a rectangle");
      for (int k = 0; k < n; ++k) fuzz::require(is_finite(e.v[k]), "a non-finite vertex was accepted");
      fuzz::require(e.radius == 0.0005 && e.group == 3, "an element of the wrong radius or group");
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
