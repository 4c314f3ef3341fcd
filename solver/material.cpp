#include "solver/material.hpp"

#include <cmath>

namespace tinydem {

namespace {
// Compliance terms of one body; a rigid body (E = infinity) adds 0.
double normal_compliance(const Material& m) { return m.rigid() ? 0.0 : (1 - m.poisson * m.poisson) / m.young; }
double shear_compliance(const Material& m) { return m.rigid() ? 0.0 : (2 - m.poisson) / m.shear_modulus(); }
}  // namespace

double effective_young(const Material& a, const Material& b) {
  return 1.0 / (normal_compliance(a) + normal_compliance(b));
}

double effective_shear(const Material& a, const Material& b) {
  return 1.0 / (shear_compliance(a) + shear_compliance(b));
}

double damping_ratio(double restitution) {
  if (restitution >= 1.0) return 0.0;  // ln(1) = 0: no damping, and no 0/0
  const double l = std::log(restitution);
  return -l / std::sqrt(l * l + M_PI * M_PI);
}

double shear_damping_factor(double poisson) { return std::sqrt((1 - poisson) / (10 * (2 - poisson))); }

ContactLaw make_contact_law(const Material& particle, const Material& other) {
  ContactLaw law;
  law.E_eff = effective_young(particle, other);
  law.G_eff = effective_shear(particle, other);
  law.beta = damping_ratio(particle.restitution);
  law.shear_damping = shear_damping_factor(particle.poisson);
  law.mu_s = particle.sliding_friction;
  law.mu_r = particle.rolling_friction;
  law.mu_t = particle.twisting_friction;
  return law;
}

}  // namespace tinydem
