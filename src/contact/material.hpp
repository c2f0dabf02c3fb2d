#pragma once
// Contact material of LAMMPS `pair_style gran/hertz/history Kn Kt gamma_n gamma_t xmu dampflag`,
// with the seed's values as defaults (SI units).

namespace vibro::inline contact {

struct Material {
  double kn = 6.1e7;               // normal stiffness [Pa]
  double kt = 7.0e7;               // tangential stiffness [Pa]
  double gamma_n = 2.9e7;          // normal damping [1/(m s)]
  double gamma_t = 2.3e5;          // tangential damping [1/(m s)]
  double mu = 0.5;                 // Coulomb friction coefficient
  bool tangential_damping = true;  // LAMMPS dampflag: off sets gamma_t to zero

  double effective_gamma_t() const { return tangential_damping ? gamma_t : 0.0; }
};

}  // namespace vibro::contact
