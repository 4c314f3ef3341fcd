// libFuzzer target: the scene file reader (read_scene), on a file written
// from the input bytes. See fuzz_common.hpp for what counts as a finding.
// Valid particles.csv, mesh.off and mesh.stl files sit next to the scene, so
// that inputs naming them (see corpus/scene/files.toml) reach those readers
// through the scene's particles_file and [[mesh]] file keys.
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "fuzz_common.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tinydem;
  static const std::string path = [] {
    const auto put = [](const char* name, const char* text) {
      const std::string p = fuzz::input_path(name);
      fuzz::write_input(p, reinterpret_cast<const std::uint8_t*>(text), std::strlen(text));
    };
    put("particles.csv",
        "x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz\n0,0,0.5,0.01,0,0,0,1,0,0,0,0,0,0\n");
    put("mesh.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 1\n4 0 1 2 3\n");
    put("mesh.stl",
        "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
        "endsolid s\n");
    return fuzz::input_path("scene.toml");
  }();
  fuzz::write_input(path, data, size);
  try {
    const Scene s = read_scene(path);
    // What validation promises about an accepted scene.
    fuzz::require(s.duration > 0 && std::isfinite(s.duration), "run.duration accepted but not finite and > 0");
    fuzz::require(s.frames >= 1, "run.frames accepted but < 1");
    fuzz::require(s.dt >= 0 && std::isfinite(s.dt), "run.dt accepted but negative or not finite");
    fuzz::require(s.domain.lo.x < s.domain.hi.x && s.domain.lo.y < s.domain.hi.y && s.domain.lo.z < s.domain.hi.z,
                  "run.domain accepted with lo >= hi");
    fuzz::require(s.material.density > 0 && s.material.young > 0, "material accepted with density or young <= 0");
    fuzz::require(s.material.restitution > 0 && s.material.restitution <= 1, "restitution accepted outside (0, 1]");
    for (const ParticleRow& p : s.particles)
      fuzz::require(p.R > 0 && std::isfinite(p.R) && is_finite(p.x) && is_finite(p.v) && is_finite(p.w) &&
                        std::abs(std::sqrt(norm2(p.q)) - 1) < 1e-9,
                    "a particle was accepted with a bad radius, non-finite state or non-unit orientation");
    for (const SpawnSpec& sp : s.spawns)
      fuzz::require(sp.count >= 1 && sp.r_min > 0 && sp.r_min <= sp.r_max && sp.rate >= 1,
                    "a spawn was accepted with a bad count or radius range");
    for (const Element& e : s.mesh.elements)
      fuzz::require(e.radius >= 0 && e.group >= 0 && e.group < static_cast<int>(s.mesh.groups.size()),
                    "a mesh element was accepted with a negative radius or a bad group");
  } catch (const std::runtime_error&) {
    // InputError (or a filesystem error): the expected answer to bad input.
  }
  return 0;
}
