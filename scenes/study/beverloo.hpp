// Beverloo's law for the discharge of a granular bed through a round
// orifice: W = C rho_b sqrt(g) (D - k d)^(5/2), with W the mass rate, rho_b
// the bulk density, D the orifice diameter and d the bead diameter.
#pragma once
#include <vector>

namespace tinydem::study {

struct BeverlooFit {
  double C = 0;         // with the exponent 5/2: exp of the mean of log(W / (rho_b sqrt(g) (D - k d)^(5/2)))
  double exponent = 0;  // least-squares slope of log W against log(D - k d), both C and exponent free
  double prefactor = 0; // W = prefactor (D - k d)^exponent of that fit (kg/s, D in m)
  int points = 0;       // those with D > k d and a finite W > 0; C and exponent NaN below 1 and 2
};

BeverlooFit fit_beverloo(const std::vector<double>& D, const std::vector<double>& W, double rho_b, double g, double d,
                         double k = 1.5);

// W of the law with C.
double beverloo_rate(double C, double rho_b, double g, double D, double d, double k = 1.5);

}  // namespace tinydem::study
