// The restitution and friction coefficients of one contact of a scene by
// tinydem's rule (docs/physics.md section 4.4): what a LIGGGHTS deck's
// per-type-pair matrices take, the inputs of make_pair_law and
// make_contact_law rather than their damping ratio.
#pragma once
#include "scenes/scene_file/scene.hpp"

namespace tinydem {

struct PairCoefficients {
  double restitution = 0;                      // e_n
  double sliding = 0, rolling = 0, twisting = 0;  // mu_s, mu_r, mu_t
  int override_index = -1;                     // the [[pair]] (Scene::pair_overrides) that set some of them; -1: none
};

// Particle material m of the scene (the one [material] when it has no [[material]] entries).
// Throws std::out_of_range for an index the scene does not have.
const Material& scene_material(const Scene& scene, unsigned m);

// Particle materials a and b: the smaller restitution and the smaller of
// each friction, unless a [[pair]] of the two sets them. Symmetric.
PairCoefficients pair_coefficients(const Scene& scene, unsigned a, unsigned b);

// Particle material a against a mesh of wall slot `slot` (MeshGroup::material):
// 0, [wall_material], takes the particle material's own values; m + 1 those
// of the pair (a, m).
PairCoefficients wall_coefficients(const Scene& scene, unsigned a, unsigned slot);

}  // namespace tinydem
