// Materials and the pairwise constants of the contact law (docs/physics.md section 4).
#pragma once
#include <limits>

namespace tinydem {

// What the normal force does at the end of a damped contact, where the
// dashpot outweighs the spring (docs/physics.md section 5.2): Signed keeps
// the attractive force k_n delta - c_n v_n < 0 (and the Coulomb limits take
// its magnitude); Floored sets it to zero, with the damping recalibrated so
// that the rebound still has the set restitution (section 4.3).
enum class NormalForce { Signed, Floored };

struct Material {
  double density = 2500;      // rho, kg/m^3
  double young = 1e8;         // E, Pa (infinity for a rigid wall)
  double poisson = 0.3;       // nu
  double restitution = 0.5;   // e_n in (0, 1]
  double sliding_friction = 0.3;   // mu_s
  double rolling_friction = 0.1;   // mu_r
  double twisting_friction = 0.2;  // mu_t
  double viscosity = 0.0;     // eta of the surrounding fluid, Pa s (Stokes drag)
  double surface_energy = 0.0;  // gamma, J/m^2: DMT adhesion with the effect cohesion (section 5.3)
  NormalForce normal_force = NormalForce::Signed;

  double shear_modulus() const { return young / (2 * (1 + poisson)); }
  bool rigid() const { return young == std::numeric_limits<double>::infinity(); }
};

// E* = 1 / ((1-nu_1^2)/E_1 + (1-nu_2^2)/E_2); an infinite E contributes nothing.
double effective_young(const Material& a, const Material& b);
// G* = 1 / ((2-nu_1)/G_1 + (2-nu_2)/G_2).
double effective_shear(const Material& a, const Material& b);
// beta = -ln(e_n) / sqrt(ln(e_n)^2 + pi^2); exactly 0 for e_n = 1.
double damping_ratio(double restitution);
// The restitution of a contact whose normal force is floored at zero, for
// damping ratio beta (docs/physics.md section 4.3): the contact ends where
// the force vanishes, before the overlap does.
double floored_restitution(double beta);
// The work of adhesion of two surfaces, w = 2 sqrt(gamma_1 gamma_2): 2 gamma
// for one material against itself (Dupre), none if either has none.
double adhesion_work(const Material& a, const Material& b);
// Its inverse: the beta for which floored_restitution(beta) = e_n; 0 for e_n = 1.
double floored_damping_ratio(double restitution);
// The damping ratio a material's restitution and normal force call for.
double damping_ratio(const Material& m);
// c_s / c_n = sqrt((1-nu) / (10 (2-nu))).
double shear_damping_factor(double poisson);

// Everything the contact kernel needs that does not depend on the geometry
// of one contact: one of these for particle-particle, one for particle-wall.
struct ContactLaw {
  double E_eff = 0;     // E*
  double G_eff = 0;     // G*
  double beta = 0;      // damping ratio from e_n
  double shear_damping = 0;  // c_s / c_n
  double mu_s = 0, mu_r = 0, mu_t = 0;
  // The least normal force: -infinity keeps it signed, 0 floors it (NormalForce).
  double F_n_min = -std::numeric_limits<double>::infinity();
  // 2 pi w: the DMT pull 2 pi w R* of the effect cohesion (section 5.3).
  double adhesion = 0;
};

// Particle material against another body (a wall, or the same material).
// Friction, restitution and the nu of the shear damping come from the
// particle material.
ContactLaw make_contact_law(const Material& particle, const Material& other);

// The most materials a World takes (WorldConfig::materials).
constexpr unsigned kMaxMaterials = 32;

// The restitution and friction of one pair of particle materials, set
// instead of derived (WorldConfig::overrides). A negative value keeps the
// pair rule's (make_pair_law).
struct PairOverride {
  unsigned a = 0, b = 0;  // the two material indices, in either order
  double restitution = -1;
  double sliding = -1, rolling = -1, twisting = -1;  // mu_s, mu_r, mu_t
};

// Particle material a against particle material b (docs/physics.md section
// 4.4): E*, G* and the work of adhesion from both; the restitution and each
// friction coefficient the smaller of the two; the normal force floored if
// either material floors it; c_s / c_n = sqrt(G* / (5 E*)) (the
// shear_damping_factor of one nu). Symmetric, bit for bit, and for a = b
// bit for bit make_contact_law(a, a). An override replaces restitution and
// friction.
ContactLaw make_pair_law(const Material& a, const Material& b, const PairOverride* o = nullptr);

}  // namespace tinydem
