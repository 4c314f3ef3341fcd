#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace tinydem::render {

namespace {

// viridis (matplotlib, van der Walt and Smith) at t = k/9: #440154 ... #FDE725.
constexpr unsigned kViridis[10] = {0x440154, 0x482878, 0x3E4A89, 0x31688E, 0x26828E,
                                   0x1F9E89, 0x35B779, 0x6DCD59, 0xB4DE2C, 0xFDE725};
// Tableau 10 without its grey (grey is the mesh's colour).
constexpr unsigned kPalette[9] = {0x1F77B4, 0xFF7F0E, 0x2CA02C, 0xD62728, 0x9467BD,
                                  0x8C564B, 0xE377C2, 0xBCBD22, 0x17BECF};

glm::vec3 rgb(unsigned hex) {
  return glm::vec3((hex >> 16) & 255, (hex >> 8) & 255, hex & 255) / 255.0f;
}

}  // namespace

glm::vec3 viridis(double t) {
  const double s = std::clamp(t, 0.0, 1.0) * 9;
  const int k = std::min(static_cast<int>(s), 8);
  const float f = static_cast<float>(s - k);
  return (1 - f) * rgb(kViridis[k]) + f * rgb(kViridis[k + 1]);
}

glm::vec3 id_color(std::uint32_t id) {
  // Knuth's multiplicative hash: neighbouring ids get unrelated colours.
  const std::uint32_t h = id * 2654435761u;
  return rgb(kPalette[(h >> 16) % 9]);
}

glm::vec3 species_color(std::uint32_t species) { return rgb(kPalette[species % 9]); }

glm::vec3 material_color(std::uint32_t material) { return rgb(kPalette[material % 9]); }

glm::vec3 uniform_color() { return rgb(0x3B7DD8); }

glm::vec3 network_color() { return rgb(0xE8112D); }

double normalized(double value, double lo, double hi) {
  if (!(hi > lo)) return 0.5;
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace tinydem::render
