#pragma once
// The contact law of hertz_history.hpp for a block of contacts stored as structure-of-arrays.
// Same operations in the same order, written without branches (selects) so the compiler
// vectorises the loop; the results are bit for bit those of the one-contact function (tested).
#include <cmath>
#include <cstddef>

#include "contact/material.hpp"

namespace vibro::inline contact {

struct ContactBlock {
  static constexpr std::size_t kSize = 128;
  // Inputs.
  double dx[kSize], dy[kSize], dz[kSize];  // delta = x_i - x_j [m]
  double rsq[kSize];                       // |delta|^2 as the caller computed it [m^2]
  double vx[kSize], vy[kSize], vz[kSize];  // v_i - v_j [m/s]
  double wx[kSize], wy[kSize], wz[kSize];  // r_i w_i + r_j w_j [m/s]
  double radsum[kSize], reff[kSize], meff[kSize];
  // History, updated in place.
  double sx[kSize], sy[kSize], sz[kSize];
  // Outputs: force on i, n x F_t, overlap.
  double fx[kSize], fy[kSize], fz[kSize];
  double gx[kSize], gy[kSize], gz[kSize];
  double overlap[kSize];
};

// Runs the law on the first n contacts of the block; `update_history` as in hertz_history().
// Compiled for several instruction sets and picked at run time (SSE2 lacks the blends the
// selects need); IEEE sqrt and division are exact in all of them, so results do not depend on
// the machine.
void hertz_history_block(const Material& mat, double dt, bool update_history, std::size_t n,
                         ContactBlock& b);

template <bool kUpdateHistory>
[[gnu::always_inline]] inline void hertz_history_block_body(const Material& mat, double dt,
                                                            std::size_t n, ContactBlock& b) {
  const double kn = mat.kn, kt = mat.kt, gamma_n = mat.gamma_n, mu = mat.mu;
  const double gamma_t = mat.effective_gamma_t();
#pragma GCC ivdep
  for (std::size_t m = 0; m < n; ++m) {
    const double dx = b.dx[m], dy = b.dy[m], dz = b.dz[m];
    // Given, not recomputed: a wall's geometry may form |delta|^2 in another order (a plane's
    // is its signed distance squared), and the law must use the caller's value.
    const double rsq = b.rsq[m];
    const double r = std::sqrt(rsq);
    const double rinv = 1.0 / r;
    const double rsqinv = 1.0 / rsq;
    const double vr1 = b.vx[m], vr2 = b.vy[m], vr3 = b.vz[m];
    const double vnnr = vr1 * dx + vr2 * dy + vr3 * dz;
    const double vn1 = dx * (vnnr * rsqinv), vn2 = dy * (vnnr * rsqinv), vn3 = dz * (vnnr * rsqinv);
    const double vt1 = vr1 - vn1, vt2 = vr2 - vn2, vt3 = vr3 - vn3;
    const double wr1 = b.wx[m] * rinv, wr2 = b.wy[m] * rinv, wr3 = b.wz[m] * rinv;
    const double overlap = b.radsum[m] - r;
    const double damp = b.meff[m] * gamma_n * vnnr * rsqinv;
    double ccel = kn * overlap * rinv - damp;
    const double polyhertz = std::sqrt(overlap * b.reff[m]);
    ccel *= polyhertz;
    const double vtr1 = vt1 - (dz * wr2 - dy * wr3);
    const double vtr2 = vt2 - (dx * wr3 - dz * wr1);
    const double vtr3 = vt3 - (dy * wr1 - dx * wr2);
    double s1 = b.sx[m], s2 = b.sy[m], s3 = b.sz[m];
    if constexpr (kUpdateHistory) {
      s1 += vtr1 * dt;
      s2 += vtr2 * dt;
      s3 += vtr3 * dt;
    }
    const bool shear_nonzero = (s1 * s1 + s2 * s2 + s3 * s3) != 0.0;
    if constexpr (kUpdateHistory) {
      const double rsht = (s1 * dx + s2 * dy + s3 * dz) * rsqinv;
      s1 -= rsht * dx;
      s2 -= rsht * dy;
      s3 -= rsht * dz;
    }
    const double meff_gt = b.meff[m] * gamma_t;
    double fs1 = -polyhertz * (kt * s1 + meff_gt * vtr1);
    double fs2 = -polyhertz * (kt * s2 + meff_gt * vtr2);
    double fs3 = -polyhertz * (kt * s3 + meff_gt * vtr3);
    const double fs_sq = fs1 * fs1 + fs2 * fs2 + fs3 * fs3;
    const double fn_limit = mu * std::fabs(ccel * r);
    const bool cap = fs_sq > fn_limit * fn_limit;
    // Computed in every lane, used only where cap holds (there fs_sq > 0).
    const double ratio = fn_limit / std::sqrt(fs_sq);
    const double h1 = meff_gt * vtr1 / kt, h2 = meff_gt * vtr2 / kt, h3 = meff_gt * vtr3 / kt;
    const bool rescale = cap & shear_nonzero;  // not &&: no branch in the loop
    b.sx[m] = rescale ? ratio * (s1 + h1) - h1 : s1;
    b.sy[m] = rescale ? ratio * (s2 + h2) - h2 : s2;
    b.sz[m] = rescale ? ratio * (s3 + h3) - h3 : s3;
    const double c1 = shear_nonzero ? fs1 * ratio : 0.0;
    const double c2 = shear_nonzero ? fs2 * ratio : 0.0;
    const double c3 = shear_nonzero ? fs3 * ratio : 0.0;
    fs1 = cap ? c1 : fs1;
    fs2 = cap ? c2 : fs2;
    fs3 = cap ? c3 : fs3;
    b.fx[m] = dx * ccel + fs1;
    b.fy[m] = dy * ccel + fs2;
    b.fz[m] = dz * ccel + fs3;
    b.gx[m] = (dy * fs3 - dz * fs2) * rinv;
    b.gy[m] = (dz * fs1 - dx * fs3) * rinv;
    b.gz[m] = (dx * fs2 - dy * fs1) * rinv;
    b.overlap[m] = overlap;
  }
}

}  // namespace vibro::contact
