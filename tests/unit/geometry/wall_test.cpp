// Analytic walls against hand-computed distances and normals, and the rheometer container's
// junctions (cone-cylinder, cone-disk rim): a grain sliding along the wall sees a continuous
// total force.
#include "geometry/wall.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/hertz_history.hpp"
#include "neighbor/wall_list.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

// Lengths of a few cm computed with a handful of flops: 1e-15 m is a few ulps.
constexpr double kLenTol = 1e-15;

void expect_delta(const Wall& w, const Vec3& x, double z_shift, const Vec3& delta,
                  double curvature) {
  WallContact c;
  ASSERT_TRUE(w.contact(x, z_shift, c)) << w.name;
  EXPECT_LE((c.delta - delta).norm(), kLenTol)
      << w.name << ": delta " << c.delta.transpose() << ", expected " << delta.transpose();
  // |delta| is within kLenTol, so |delta|^2 within 2 |delta| kLenTol + kLenTol^2.
  EXPECT_NEAR(c.rsq, delta.squaredNorm(), 2.0 * delta.norm() * kLenTol + kLenTol * kLenTol)
      << w.name;
  EXPECT_NEAR(c.curvature_radius, curvature, 1e-15) << w.name;
}

TEST(Walls, Plane) {
  const Vec3 n = Vec3(1, 1, 0) / std::sqrt(2.0);
  const Wall w = test::make_wall(Plane{Vec3(0.0, 0.0, 0.01), n}, "tilted plane");
  // (0.03, 0.01, 0.5): distance along n = (0.03 + 0.01)/sqrt2.
  const double dist = 0.04 / std::sqrt(2.0);
  expect_delta(w, Vec3(0.03, 0.01, 0.5), 0.0, dist * n, 0.0);
  // A vertical shift moves the point by (0, 0, 1 mm), along this plane (n_z = 0): no change.
  expect_delta(w, Vec3(0.03, 0.01, 0.5), 0.001, dist * n, 0.0);
  // A floor shifted up by 1 mm: a grain at z = 3 mm is 2 mm above it.
  const Wall floor = test::make_wall(Plane{Vec3(0, 0, 0), Vec3::UnitZ()}, "floor", true);
  expect_delta(floor, Vec3(0.1, 0.2, 0.003), 0.001, Vec3(0, 0, 0.002), 0.0);
}

TEST(Walls, CylinderInside) {
  Cylinder cyl{0.045};
  cyl.cx = 0.01;
  cyl.cy = -0.02;
  cyl.zmin = 0.015;
  cyl.zmax = 0.2;
  const Wall w = test::make_wall(cyl, "cylinder");
  // Grain 40 mm from the axis along (3, 4)/5: 5 mm from the wall, delta points inward.
  const Vec3 x(0.01 + 0.024, -0.02 + 0.032, 0.05);
  expect_delta(w, x, 0.0, Vec3(-0.003, -0.004, 0.0), -0.09);
  // Below zmin the closest point is the bottom rim: 3 mm lower adds -3 mm along z.
  expect_delta(w, Vec3(x.x(), x.y(), 0.012), 0.0, Vec3(-0.003, -0.004, -0.003), -0.09);
  // A moving cylinder shifted up by 40 mm: the same grain is now below its rim by 5 mm.
  Wall moving = w;
  moving.moving = true;
  expect_delta(moving, x, 0.04, Vec3(-0.003, -0.004, 0.05 - 0.055), -0.09);
  // On the axis there is no normal: not seen.
  WallContact c;
  EXPECT_FALSE(w.contact(Vec3(0.01, -0.02, 0.05), 0.0, c));
}

TEST(Walls, ConeInside) {
  const Wall w = test::make_wall(Cone{0.010, 0.045, 0.0, 0.015}, "cone");
  // Generator from (rho, z) = (10 mm, 0) to (45 mm, 15 mm); its inward unit normal is
  // (-15, 35)/sqrt(15^2 + 35^2). A grain 1.9 mm inside the foot point at 40 % of the way up:
  const double len = std::sqrt(0.015 * 0.015 + 0.035 * 0.035);
  const double nr = -0.015 / len, nz = 0.035 / len;
  const double rho_w = 0.010 + 0.4 * 0.035, z_w = 0.4 * 0.015, h = 0.0019;
  const double rho = rho_w + h * nr, z = z_w + h * nz;
  // Put it at azimuth 30 degrees to test the radial direction too.
  const double c30 = std::sqrt(3.0) / 2.0, s30 = 0.5;
  expect_delta(w, Vec3(rho * c30, rho * s30, z), 0.0, h * Vec3(nr * c30, nr * s30, nz),
               -2.0 * rho_w);
  // Below the bottom rim's normal (t < 0): the closest point is the rim (10 mm, 0).
  expect_delta(w, Vec3(0.008, 0.0, 0.001), 0.0, Vec3(-0.002, 0.0, 0.001), -0.02);
  // Shifted up by 2 mm (moving container): same grain, relative height -1 mm; t < 0 still.
  Wall moving = w;
  moving.moving = true;
  expect_delta(moving, Vec3(0.008, 0.0, 0.001), 0.002, Vec3(-0.002, 0.0, -0.001), -0.02);
}

TEST(Walls, Disk) {
  const Wall w = test::make_wall(Disk{Vec3(0, 0, 0), Vec3::UnitZ(), 0.010}, "disk");
  expect_delta(w, Vec3(0.003, 0.004, 0.0015), 0.0, Vec3(0, 0, 0.0015), 0.0);
  // Beyond the rim the closest point is on the rim: (12 mm, 0) sees (10 mm, 0).
  expect_delta(w, Vec3(0.012, 0.0, 0.001), 0.0, Vec3(0.002, 0.0, 0.001), 0.0);
  // One-sided: a grain below is not seen.
  WallContact c;
  EXPECT_FALSE(w.contact(Vec3(0.001, 0.0, -0.0001), 0.0, c));
  // A tilted disk through (0, 0, 1 cm), normal (0, 1, 1)/sqrt2.
  const Vec3 n = Vec3(0, 1, 1) / std::sqrt(2.0);
  const Wall tilted = test::make_wall(Disk{Vec3(0, 0, 0.01), n, 0.02}, "tilted disk");
  expect_delta(tilted, Vec3(0.005, 0.0, 0.01) + 0.001 * n, 0.0, 0.001 * n, 0.0);
}

// --- The rheometer container's junctions ----------------------------------------------------

std::vector<Wall> container() {
  return {test::make_wall(Disk{Vec3(0, 0, 0), Vec3::UnitZ(), 0.010}, "disk"),
          test::make_wall(Cone{0.010, 0.045, 0.0, 0.015}, "cone"),
          test::make_wall(Cylinder{0.045, 0.0, 0.0, 0.015, 0.2}, "cylinder")};
}

struct WallForce {
  Vec3 total = Vec3::Zero();
  double lipschitz = 0.0;  // bound on |dF/dx| near this point, see below
};

// Sum over walls of the static Hertz force (zero velocities) on a grain of radius r at x.
WallForce total_wall_force(const std::vector<Wall>& walls, const Vec3& x, double r) {
  const Material mat;
  WallForce out;
  for (const Wall& w : walls) {
    WallContact wc;
    if (!w.contact(x, 0.0, wc) || wc.rsq >= r * r) continue;
    ContactKinematics c;
    c.delta = wc.delta;
    c.rsq = wc.rsq;
    c.contact_distance = r;
    c.reduced_radius = wall_reduced_radius(r, wc.curvature_radius);
    c.reduced_mass = test::sphere_mass(r, test::kDensity);
    c.relative_velocity = Vec3::Zero();
    c.spin_sum = Vec3::Zero();
    Vec3 shear = Vec3::Zero();
    const ContactForce f = hertz_history(mat, c, 1e-5, false, shear);
    out.total += f.force;
    // |F| = K d^1.5 with d 1-Lipschitz in x: |d|F|/dx| <= 1.5 K d^0.5; the direction n turns
    // at most 1/|delta| per unit move, adding |F| / |delta|.
    const double k = mat.kn * std::sqrt(c.reduced_radius);
    out.lipschitz += 1.5 * k * std::sqrt(f.overlap) + f.force.norm() / std::sqrt(wc.rsq);
  }
  return out;
}

// Walks a polyline of grain centres in the (x, z) plane (y = 0), checking that the total wall
// force never jumps more than the local Lipschitz bound times the spacing explains.
void check_continuous_along(const std::vector<Vec3>& path, double spacing, double r,
                            double* max_force, int* max_walls_touched) {
  const auto walls = container();
  WallForce prev = total_wall_force(walls, path.front(), r);
  *max_force = 0.0;
  *max_walls_touched = 0;
  int samples = 0;
  for (std::size_t seg = 0; seg + 1 < path.size(); ++seg) {
    const Vec3 a = path[seg], b = path[seg + 1];
    const int n = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int k = 1; k <= n; ++k) {
      const Vec3 x = a + (b - a) * (static_cast<double>(k) / n);
      const WallForce f = total_wall_force(walls, x, r);
      const double h = (b - a).norm() / n;
      // Bound: the larger of the two endpoints' Lipschitz constants, doubled for the curvature
      // of |F|(d) between them and R* varying along the cone (a relative change of ~h/rho).
      const double bound = 2.0 * std::max(f.lipschitz, prev.lipschitz) * h + 1e-12;
      ASSERT_LE((f.total - prev.total).norm(), bound)
          << "force jumps at x = " << x.transpose() << " (segment " << seg << "): from "
          << prev.total.transpose() << " to " << f.total.transpose();
      *max_force = std::max(*max_force, f.total.norm());
      int touched = 0;
      for (const Wall& w : walls) {
        WallContact wc;
        if (w.contact(x, 0.0, wc) && wc.rsq < r * r) ++touched;
      }
      *max_walls_touched = std::max(*max_walls_touched, touched);
      prev = f;
      ++samples;
    }
  }
  EXPECT_GT(samples, 10000);
}

TEST(Walls, ContainerForceContinuousAcrossJunctions) {
  const double r = test::kRadius, d0 = 2e-5;  // 1 % overlap, a typical resting contact
  const double off = r - d0;                  // centre distance from each wall face
  // Inward unit normal of the cone generator in (rho, z).
  const double len = std::sqrt(0.015 * 0.015 + 0.035 * 0.035);
  const double nr = -0.015 / len, nz = 0.035 / len;
  // The grain slides with constant overlap d0 on each face; at a concave corner the offset
  // faces meet, and there it touches both walls.
  //  disk offset: z = off;  cone offset: points p with (p - cone point) . n = off;
  //  cylinder offset: rho = 0.045 - off.
  // Corner disk/cone: z = off and (rho - 0.010) nr + z nz = off.
  const double rho_dc = 0.010 + (off - off * nz) / nr;
  // Corner cone/cylinder: rho = 0.045 - off and (rho - 0.045) nr + (z - 0.015) nz = off.
  const double z_cc = 0.015 + (off - (-off) * nr) / nz;
  const std::vector<Vec3> path = {Vec3(0.004, 0, off), Vec3(rho_dc, 0, off),
                                  Vec3(0.045 - off, 0, z_cc), Vec3(0.045 - off, 0, 0.03)};
  // Check the hand-built path really slides on the cone in between (overlap d0 there).
  WallContact wc;
  ASSERT_TRUE(container()[1].contact(0.5 * (path[1] + path[2]), 0.0, wc));
  ASSERT_NEAR(std::sqrt(wc.rsq), off, 1e-12);  // construction round-off of cm-scale points
  double fmax = 0.0;
  int touched = 0;
  // 0.1 um spacing: ~600k samples over ~6 cm.
  check_continuous_along(path, 1e-7, r, &fmax, &touched);
  EXPECT_EQ(touched, 2) << "the corners must put the grain on two walls at once";
  // Along the faces the force is the one-wall Hertz force; at the corners (two walls) it may
  // be larger, but never by more than the two contributions.
  EXPECT_GT(fmax, 0.5 * Material{}.kn * std::sqrt(r) * std::pow(d0, 1.5));
  EXPECT_LT(fmax, 3.0 * Material{}.kn * std::sqrt(2.0 * r) * std::pow(d0, 1.5));

  // A second path: straight across the cone-cylinder corner region at fixed height, pressing
  // into both walls (overlaps up to ~0.1 r), to probe the clamped ends off the offset curve.
  const std::vector<Vec3> across = {Vec3(0.040, 0, 0.0158), Vec3(0.0435, 0, 0.0158)};
  check_continuous_along(across, 1e-8, r, &fmax, &touched);
  EXPECT_EQ(touched, 2);
  // And vertically down through the disk rim into the cone's bottom edge.
  const std::vector<Vec3> down = {Vec3(0.0101, 0, 0.004), Vec3(0.0101, 0, 0.0017)};
  check_continuous_along(down, 1e-8, r, &fmax, &touched);
  EXPECT_EQ(touched, 2);
}

TEST(Walls, WallListKeepsHistoryOfStillListedWalls) {
  const auto walls = container();
  const double r = test::kRadius;
  // Grain 0 near the cone-cylinder corner (both walls within r + skin), grain 1 in the middle.
  std::vector<Vec3> x = {Vec3(0.0425, 0, 0.0165), Vec3(0.0, 0.0, 0.05)};
  const std::vector<double> radius = {r, r};
  WallList list;
  list.build(x, radius, walls, 0.0, 0.001);
  ASSERT_EQ(list.end(0) - list.begin(0), 2);
  EXPECT_EQ(list.end(1) - list.begin(1), 0);
  EXPECT_EQ(list.wall(list.begin(0)), 1);
  EXPECT_EQ(list.wall(list.begin(0) + 1), 2);
  list.shear(list.begin(0)) = Vec3(1, 2, 3);
  list.shear(list.begin(0) + 1) = Vec3(4, 5, 6);
  // Move up along the cylinder: the cone drops out, the cylinder's history stays.
  x[0].z() = 0.03;
  list.build(x, radius, walls, 0.0, 0.001);
  ASSERT_EQ(list.end(0) - list.begin(0), 1);
  EXPECT_EQ(list.wall(list.begin(0)), 2);
  EXPECT_EQ(list.shear(list.begin(0)), Vec3(4, 5, 6));
  // Back down: the cone comes back with a fresh (zero) history.
  x[0].z() = 0.0165;
  list.build(x, radius, walls, 0.0, 0.001);
  ASSERT_EQ(list.end(0) - list.begin(0), 2);
  EXPECT_EQ(list.shear(list.begin(0)), Vec3::Zero());
  EXPECT_EQ(list.shear(list.begin(0) + 1), Vec3(4, 5, 6));
}

}  // namespace
}  // namespace vibro
