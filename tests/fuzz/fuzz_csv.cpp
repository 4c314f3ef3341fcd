// libFuzzer target: the particle CSV reader (read_particles_csv).
#include <cmath>
#include <stdexcept>

#include "fuzz_common.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tinydem;
  static const std::string path = fuzz::input_path("particles.csv");
  fuzz::write_input(path, data, size);
  try {
    const ParticleTable rows = read_particles_csv(path);
    for (const ParticleRow& r : rows) {
      fuzz::require(r.R > 0 && std::isfinite(r.R), "a row with a radius that is not finite and > 0");
      fuzz::require(is_finite(r.x) && is_finite(r.v) && is_finite(r.w), "a row with a non-finite value");
      fuzz::require(std::abs(std::sqrt(norm2(r.q)) - 1) < 1e-12, "a row whose quaternion is not unit after reading");
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
