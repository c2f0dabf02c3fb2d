// The vectorised contact law (hertz_history_block) must give bit for bit what the one-contact
// function gives, for every branch: sticking, Coulomb-capped with and without history, history
// update on and off. The engine relies on it to stay equal to the LAMMPS-order evaluation.
#include "contact/hertz_history_batch.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "contact/hertz_history.hpp"

namespace vibro {
namespace {

TEST(ContactBlock, BitwiseEqualToScalarLawOnRandomContacts) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Material mat;
  const double dt = 1e-5;
  int capped = 0, zero_history = 0;
  for (bool update : {true, false}) {
    ContactBlock b;
    std::vector<Vec3> shear(ContactBlock::kSize);
    std::vector<ContactKinematics> kin(ContactBlock::kSize);
    for (std::size_t m = 0; m < ContactBlock::kSize; ++m) {
      const double ri = 0.002 * (1.0 + 0.3 * u(rng)), rj = 0.002 * (1.0 + 0.3 * u(rng));
      Vec3 n(u(rng), u(rng), u(rng));
      n.normalize();
      const double overlap = 1e-5 * (1.0 + u(rng));
      ContactKinematics& c = kin[m];
      c.delta = (ri + rj - overlap) * n;
      c.rsq = c.delta.squaredNorm();
      c.contact_distance = ri + rj;
      c.reduced_radius = ri * rj / (ri + rj);
      c.reduced_mass = 1.35e-4;
      c.relative_velocity = Vec3(u(rng), u(rng), u(rng)) * 0.3;
      c.spin_sum = Vec3(u(rng), u(rng), u(rng)) * 0.02;
      // A quarter of the contacts start with no history (the LAMMPS zero-history branch), the
      // others with a history large enough to exceed the Coulomb limit now and then.
      shear[m] = (m % 4 == 0) ? Vec3(Vec3::Zero()) : Vec3(Vec3(u(rng), u(rng), u(rng)) * 2e-5);
      b.dx[m] = c.delta.x(), b.dy[m] = c.delta.y(), b.dz[m] = c.delta.z();
      b.rsq[m] = c.rsq;
      b.vx[m] = c.relative_velocity.x(), b.vy[m] = c.relative_velocity.y(),
      b.vz[m] = c.relative_velocity.z();
      b.wx[m] = c.spin_sum.x(), b.wy[m] = c.spin_sum.y(), b.wz[m] = c.spin_sum.z();
      b.sx[m] = shear[m].x(), b.sy[m] = shear[m].y(), b.sz[m] = shear[m].z();
      b.radsum[m] = c.contact_distance;
      b.reff[m] = c.reduced_radius;
      b.meff[m] = c.reduced_mass;
    }
    hertz_history_block(mat, dt, update, ContactBlock::kSize, b);
    for (std::size_t m = 0; m < ContactBlock::kSize; ++m) {
      const Vec3 before = shear[m];
      const ContactForce f = hertz_history(mat, kin[m], dt, update, shear[m]);
      if (before.squaredNorm() == 0.0) ++zero_history;
      const Vec3 n = kin[m].delta.normalized();
      const double fn = std::fabs(f.force.dot(n));
      const double ft = (f.force - f.force.dot(n) * n).norm();
      if (ft > mat.mu * fn * (1.0 - 1e-9)) ++capped;  // sitting on the Coulomb limit
      EXPECT_EQ(f.force.x(), b.fx[m]) << m;
      EXPECT_EQ(f.force.y(), b.fy[m]) << m;
      EXPECT_EQ(f.force.z(), b.fz[m]) << m;
      EXPECT_EQ(f.n_cross_ft.x(), b.gx[m]) << m;
      EXPECT_EQ(f.n_cross_ft.y(), b.gy[m]) << m;
      EXPECT_EQ(f.n_cross_ft.z(), b.gz[m]) << m;
      EXPECT_EQ(shear[m].x(), b.sx[m]) << m;
      EXPECT_EQ(shear[m].y(), b.sy[m]) << m;
      EXPECT_EQ(shear[m].z(), b.sz[m]) << m;
      EXPECT_EQ(f.overlap, b.overlap[m]) << m;
    }
  }
  EXPECT_GT(zero_history, 0);
  EXPECT_GT(capped, 10);  // the cap branch is exercised
  std::cout << "contacts with zero history " << zero_history << ", at the Coulomb cap " << capped
            << " of " << 2 * ContactBlock::kSize << "\n";
}

}  // namespace
}  // namespace vibro
