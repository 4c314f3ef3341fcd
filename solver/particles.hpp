// Particle state, structure of arrays (docs/physics.md section 1). Index order is the
// solver's business (it sorts by cell); `id` is the stable identity.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

struct Particles {
  std::vector<Vec3> x, v, w;   // position, velocity, angular velocity (world frame)
  std::vector<Quat> q;         // orientation, body -> world
  std::vector<double> R, inv_m, inv_I;
  std::vector<std::uint32_t> id;
  std::vector<std::uint8_t> material;  // index into the World's materials (docs/physics.md section 4.4)

  std::size_t size() const { return x.size(); }

  void push_back(const Vec3& x_, double R_, double density, const Vec3& v_, const Vec3& w_, const Quat& q_,
                 std::uint32_t id_, std::uint8_t material_ = 0);
  // Keeps particle order[k] as particle k: order is either ascending (it
  // drops the particles not in it) or a permutation of all of them.
  void permute(const std::vector<std::uint32_t>& order);

  double mass(std::size_t i) const { return 1.0 / inv_m[i]; }
  double inertia(std::size_t i) const { return 1.0 / inv_I[i]; }
};

// FNV-1a over the bytes of x, v, w, q (with_q) and id, in index order: a
// fingerprint of the state's bits, for determinism checks. The materials,
// which never change, are not part of it.
std::uint64_t state_hash(const Particles& p, bool with_q = true);

// m = 4/3 pi rho R^3 and I = 2/5 m R^2.
double sphere_mass(double density, double R);

}  // namespace tinydem
