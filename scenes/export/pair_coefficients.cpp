// The restitution and friction of a pair of materials by tinydem's rule (pair_coefficients.hpp).
#include "scenes/export/pair_coefficients.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tinydem {

const Material& scene_material(const Scene& scene, unsigned m) {
  if (m >= scene.material_count())
    throw std::out_of_range("scene_material: no material " + std::to_string(m) + " in " + scene.file);
  return scene.materials.empty() ? scene.material : scene.materials[m];
}

PairCoefficients pair_coefficients(const Scene& scene, unsigned a, unsigned b) {
  const Material& A = scene_material(scene, a);
  const Material& B = scene_material(scene, b);
  PairCoefficients c;
  c.restitution = std::min(A.restitution, B.restitution);
  c.sliding = std::min(A.sliding_friction, B.sliding_friction);
  c.rolling = std::min(A.rolling_friction, B.rolling_friction);
  c.twisting = std::min(A.twisting_friction, B.twisting_friction);
  for (std::size_t k = 0; k < scene.pair_overrides.size(); ++k) {
    const PairOverride& o = scene.pair_overrides[k];
    if (!((o.a == a && o.b == b) || (o.a == b && o.b == a))) continue;
    if (o.restitution >= 0) c.restitution = o.restitution;
    if (o.sliding >= 0) c.sliding = o.sliding;
    if (o.rolling >= 0) c.rolling = o.rolling;
    if (o.twisting >= 0) c.twisting = o.twisting;
    c.override_index = int(k);
  }
  return c;
}

PairCoefficients wall_coefficients(const Scene& scene, unsigned a, unsigned slot) {
  if (slot > scene.material_count())
    throw std::out_of_range("wall_coefficients: no wall slot " + std::to_string(slot) + " in " + scene.file);
  if (slot > 0) return pair_coefficients(scene, a, slot - 1);
  const Material& A = scene_material(scene, a);
  PairCoefficients c;
  c.restitution = A.restitution;
  c.sliding = A.sliding_friction;
  c.rolling = A.rolling_friction;
  c.twisting = A.twisting_friction;
  return c;
}

}  // namespace tinydem
