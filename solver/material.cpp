#include "solver/material.hpp"

#include <algorithm>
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

// With the force floored, the normal motion maps exactly onto that of a
// linear spring-dashpot of damping ratio beta (the phase-space map
// delta ~ x^(4/5) takes k delta^(3/2) + beta sqrt(5 m k_n) v into
// k x + 2 beta sqrt(m k) v, and the point where the force vanishes into the
// point where it vanishes), whose restitution with the force floored is
// known in closed form (Schwager and Poeschel 2007, Granular Matter 9, 465):
//   beta < 1:  e = exp(-beta/w (pi - atan2(2 beta w, 1 - 2 beta^2))),  w = sqrt(1 - beta^2)
//   beta = 1:  e = exp(-2)
//   beta > 1:  e = exp(-beta/W ln((beta + W)/(beta - W))),             W = sqrt(beta^2 - 1)
double floored_restitution(double beta) {
  if (beta <= 0) return 1.0;
  if (beta < 1) {
    const double w = std::sqrt(1 - beta * beta);
    return std::exp(-beta / w * (M_PI - std::atan2(2 * beta * w, 1 - 2 * beta * beta)));
  }
  if (beta == 1) return std::exp(-2.0);
  const double W = std::sqrt(beta * beta - 1);
  return std::exp(-beta / W * std::log((beta + W) / (beta - W)));
}

// floored_restitution falls from 1 at beta = 0 towards 0 as beta grows
// (as 1/(4 beta^2)): bracket, then bisect to the last bit.
double floored_damping_ratio(double restitution) {
  if (restitution >= 1.0) return 0.0;
  double lo = 0, hi = 1;
  while (floored_restitution(hi) > restitution && hi < 1e300) lo = hi, hi *= 2;
  for (int k = 0; k < 2000; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (floored_restitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double adhesion_work(const Material& a, const Material& b) {
  return 2 * std::sqrt(a.surface_energy * b.surface_energy);
}

double damping_ratio(const Material& m) {
  return m.normal_force == NormalForce::Floored ? floored_damping_ratio(m.restitution) : damping_ratio(m.restitution);
}

double shear_damping_factor(double poisson) { return std::sqrt((1 - poisson) / (10 * (2 - poisson))); }

ContactLaw make_contact_law(const Material& particle, const Material& other) {
  ContactLaw law;
  law.E_eff = effective_young(particle, other);
  law.G_eff = effective_shear(particle, other);
  law.beta = damping_ratio(particle);
  law.shear_damping = shear_damping_factor(particle.poisson);
  law.mu_s = particle.sliding_friction;
  law.mu_r = particle.rolling_friction;
  law.mu_t = particle.twisting_friction;
  if (particle.normal_force == NormalForce::Floored) law.F_n_min = 0;
  law.adhesion = 2 * M_PI * adhesion_work(particle, other);
  return law;
}

ContactLaw make_pair_law(const Material& a, const Material& b, const PairOverride* o) {
  ContactLaw law = make_contact_law(a, b);  // E*, G*, adhesion: symmetric already
  const bool floored = a.normal_force == NormalForce::Floored || b.normal_force == NormalForce::Floored;
  law.F_n_min = floored ? 0 : -std::numeric_limits<double>::infinity();
  // The same nu twice gives shear_damping_factor(nu) itself: a = b keeps make_contact_law's bits.
  law.shear_damping = a.poisson == b.poisson ? shear_damping_factor(a.poisson) : std::sqrt(law.G_eff / (5 * law.E_eff));
  double e = std::min(a.restitution, b.restitution);
  law.mu_s = std::min(a.sliding_friction, b.sliding_friction);
  law.mu_r = std::min(a.rolling_friction, b.rolling_friction);
  law.mu_t = std::min(a.twisting_friction, b.twisting_friction);
  if (o) {
    if (o->restitution >= 0) e = o->restitution;
    if (o->sliding >= 0) law.mu_s = o->sliding;
    if (o->rolling >= 0) law.mu_r = o->rolling;
    if (o->twisting >= 0) law.mu_t = o->twisting;
  }
  law.beta = floored ? floored_damping_ratio(e) : damping_ratio(e);
  return law;
}

}  // namespace tinydem
