// Time-step estimates and Hertz closed forms (docs/physics.md section 11).
#pragma once
#include "solver/material.hpp"

namespace tinydem {

// dt = R_min sqrt(rho (1 - nu^2) / E): about 0.17 of the Rayleigh time.
double reference_dt(double R_min, const Material& m);
// T_R = pi R_min sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleigh_time(double R_min, const Material& m);
// Hertz contact time of an elastic impact at speed v: 2.87 (m*^2 / (R* E*^2 v))^(1/5).
double hertz_contact_time(double m_eff, double R_eff, double E_eff, double v);
// Hertz maximum overlap: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
double hertz_max_overlap(double m_eff, double R_eff, double E_eff, double v);

}  // namespace tinydem
