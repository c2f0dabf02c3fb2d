#pragma once
// The seed's small-oscillation analysis of the Hertz case (appendix C, k1 -> infinity limit).
// In its dimensionless form the top block obeys
//   y'' + g y' + (1 + y)^beta sign(1 + y) = 1 - F + a (w^2 cos(w t) + g w sin(w t)),
// with g = gamma', F = F'_P, a = A', w = omega'. Expanding to second order,
//   y'' + g y' + beta y + lambda y^2 = -F + a f(t),   lambda = beta (beta - 1) / 2 = 3/8,
// and splitting y = q + psi into the period average q and the fast part psi, the average obeys
//   beta q + lambda q^2 = -F - lambda <psi^2>   (steady state).
// For <psi^2> we evaluate three estimates: the expression printed in the seed,
// w^2 (a^2 w^2 + g^2) / 2; the inertial approximation psi'' = a f(t) worked out again,
// a^2 (1 + g^2 / w^2) / 2; and the linear response of psi'' + g psi' + beta psi = a f(t).
#include <vector>

namespace vibro::twoblock {

struct SmallOscillationCase {
  double amplitude = 0.01;  // a = A'
  double force = 0.05;      // F = F'_P
  double omega = 5.0;       // w = omega'
  double gamma = 5.0;       // g = gamma'
  double beta = 1.5;
};

struct SmallOscillationRow {
  SmallOscillationCase c;
  double q_numeric = 0.0;     // <y> of the full equation, integrated
  double psi2_numeric = 0.0;  // <(y - <y>)^2>
  double psi2_seed = 0.0;     // the seed's printed expression
  double psi2_inertial = 0.0;
  double psi2_linear = 0.0;
  double q_seed = 0.0;  // q from the quadratic balance with each <psi^2>
  double q_inertial = 0.0;
  double q_linear = 0.0;
  double q_static = 0.0;  // q without fluctuations (psi = 0)
};

// Steady-state q of beta q + lambda q^2 = -F - lambda psi2 (the root near zero).
double small_oscillation_mean(double beta, double force, double psi2);

SmallOscillationRow evaluate_small_oscillation(const SmallOscillationCase& c);

}  // namespace vibro::twoblock
