#include "solver/timestep.hpp"

#include <cmath>

namespace tinydem {

double reference_dt(double R_min, const Material& m) {
  return R_min * std::sqrt(m.density * (1 - m.poisson * m.poisson) / m.young);
}

double rayleigh_time(double R_min, const Material& m) {
  return M_PI * R_min * std::sqrt(m.density / m.shear_modulus()) / (0.1631 * m.poisson + 0.8766);
}

double hertz_contact_time(double m_eff, double R_eff, double E_eff, double v) {
  return 2.87 * std::pow(m_eff * m_eff / (R_eff * E_eff * E_eff * v), 0.2);
}

double hertz_max_overlap(double m_eff, double R_eff, double E_eff, double v) {
  return std::pow(15 * m_eff * v * v / (16 * E_eff * std::sqrt(R_eff)), 0.4);
}

}  // namespace tinydem
