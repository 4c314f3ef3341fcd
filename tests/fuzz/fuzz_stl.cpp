// libFuzzer target: the STL mesh reader (read_mesh_file on a .stl file,
// ASCII or binary, decided by the reader from the content).
#include <stdexcept>
#include <vector>

#include "fuzz_common.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tinydem;
  static const std::string path = fuzz::input_path("mesh.stl");
  fuzz::write_input(path, data, size);
  try {
    const std::vector<Element> elements = read_mesh_file(path, 0.0005, {}, 1);
    fuzz::require(!elements.empty(), "an STL file with no triangles was accepted");
    for (const Element& e : elements) {
      fuzz::require(e.shape == Shape::Triangle, "an STL element that is not a triangle");
      for (int k = 0; k < 3; ++k) fuzz::require(is_finite(e.v[k]), "a non-finite vertex was accepted");
      fuzz::require(e.radius == 0.0005 && e.group == 1, "an element with the wrong radius or group");
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
