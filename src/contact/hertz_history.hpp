#pragma once
// The Hertz-Mindlin contact with tangential history, as LAMMPS `gran/hertz/history` (pairs) and
// `wall/gran hertz/history` (walls) evaluate it. One function serves grain-grain, grain-wall and
// grain-clump contacts. For a contact of body i with partner j (a grain, a clump member, or a wall
// seen as a body of infinite mass):
//
//   delta = x_i - x_j,  r = |delta|,  n = delta / r,  overlap d = r_contact - r > 0,
//   a = sqrt(d R*),  v_n = (v_i - v_j) . n,
//   F_n   = a (kn d - m* gamma_n v_n) n,
//   v_tr  = (v_i - v_j) - v_n n - (r_i w_i + r_j w_j) x n,
//   s    += v_tr dt  (only when history updates), then s -= (s . n) n / 1 (projection on the
//          tangent plane, with n built from delta as LAMMPS does: s -= (s . delta) delta / r^2),
//   F_t   = -a (kt s + m* gamma_t v_tr),
//   if |F_t| > mu |F_n|: F_t *= mu|F_n|/|F_t| and s = (mu|F_n|/|F_t|)(s + m* gamma_t v_tr / kt)
//          - m* gamma_t v_tr / kt (LAMMPS' rescale, only where |s| was non-zero before the
//          projection; otherwise F_t = 0),
//   force on i = F_n + F_t,  torque on i = -r_i n x F_t,  on j = -r_j n x F_t.
//
// The order of floating-point operations follows LAMMPS so that two-body runs agree to round-off.
#include <cmath>

#include "contact/material.hpp"
#include "core/vec3.hpp"

namespace vibro::inline contact {

struct ContactKinematics {
  Vec3 delta;               // x_i - x_j, or x_i - (closest wall point) [m]
  double rsq;               // |delta|^2 [m^2]
  double contact_distance;  // r_i + r_j for pairs, r_i for walls [m]
  double reduced_radius;    // R* [m]
  double reduced_mass;      // m* [kg]
  Vec3 relative_velocity;   // v_i - v_j (v_j: the wall's velocity) [m/s]
  Vec3 spin_sum;            // r_i w_i + r_j w_j [m/s]
};

struct ContactForce {
  Vec3 force;       // force on i [N]; j receives -force
  Vec3 n_cross_ft;  // n x F_t [N]; torque on i is -r_i * this, on j -r_j * this
  // Pieces the energy ledger needs (all evaluated at this step).
  double overlap;         // d [m]
  double contact_radius;  // a = sqrt(d R*) [m]
};

// Evaluates one touching contact (caller guarantees rsq < contact_distance^2) and updates the
// tangential history `shear` in place when `update_history` is true (LAMMPS skips the update
// during run setup).
[[gnu::always_inline]] inline ContactForce hertz_history(const Material& mat,
                                                         const ContactKinematics& c, double dt,
                                                         bool update_history, Vec3& shear) {
  const double r = std::sqrt(c.rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / c.rsq;
  const Vec3& del = c.delta;
  const Vec3& vr = c.relative_velocity;

  // Normal part of the relative velocity.
  const double vnnr = vr.x() * del.x() + vr.y() * del.y() + vr.z() * del.z();
  const Vec3 vn = del * (vnnr * rsqinv);
  const Vec3 vt = vr - vn;
  const Vec3 wr = c.spin_sum * rinv;

  // Normal force: Hookean-like kernel times the Hertz factor a = sqrt(d R*).
  const double overlap = c.contact_distance - r;
  const double damp = c.reduced_mass * mat.gamma_n * vnnr * rsqinv;
  double ccel = mat.kn * overlap * rinv - damp;
  const double polyhertz = std::sqrt(overlap * c.reduced_radius);
  ccel *= polyhertz;

  // Relative tangential velocity at the contact point.
  const Vec3 vtr(vt.x() - (del.z() * wr.y() - del.y() * wr.z()),
                 vt.y() - (del.x() * wr.z() - del.z() * wr.x()),
                 vt.z() - (del.y() * wr.x() - del.x() * wr.y()));

  if (update_history) shear += vtr * dt;
  // LAMMPS tests |s| != 0 (taken before the projection); |s|^2 != 0 is the same test.
  const bool shear_nonzero = shear.squaredNorm() != 0.0;
  if (update_history) {
    const double rsht = (shear.x() * del.x() + shear.y() * del.y() + shear.z() * del.z()) * rsqinv;
    shear -= rsht * del;
  }

  const double gamma_t = mat.effective_gamma_t();
  const double meff_gt = c.reduced_mass * gamma_t;
  Vec3 fs = -polyhertz * (mat.kt * shear + meff_gt * vtr);

  // Coulomb cap, compared squared to spare two square roots on the common unsliding path.
  const double fs_sq = fs.x() * fs.x() + fs.y() * fs.y() + fs.z() * fs.z();
  const double fn_limit = mat.mu * std::fabs(ccel * r);
  if (fs_sq > fn_limit * fn_limit) {
    if (shear_nonzero) {
      const double ratio = fn_limit / std::sqrt(fs_sq);
      const Vec3 damp_shift = meff_gt * vtr / mat.kt;
      shear = ratio * (shear + damp_shift) - damp_shift;
      fs *= ratio;
    } else {
      fs.setZero();
    }
  }

  ContactForce out;
  out.force = del * ccel + fs;
  out.n_cross_ft = Vec3(del.y() * fs.z() - del.z() * fs.y(), del.z() * fs.x() - del.x() * fs.z(),
                        del.x() * fs.y() - del.y() * fs.x()) *
                   rinv;
  out.overlap = overlap;
  out.contact_radius = polyhertz;
  return out;
}

}  // namespace vibro::contact
