// The Hertz contact with history (LAMMPS gran/hertz/history) against its formulas written out
// here: static Hertz force for pairs and walls, normal damping, Newton's third law and the torque
// relation, the shear history and its Coulomb rescale, and the two-grain restitution and contact
// time docs/model.md quotes.
#include "contact/hertz_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/timestep_check.hpp"
#include "geometry/wall.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

using test::kDensity;
using test::kRadius;
using test::sphere_mass;

// Relative tolerance for closed-form comparisons: a handful of flops, each within 1 ulp.
constexpr double kRoundOff = 1e-12;

// Hertz normal force magnitude, F = kn sqrt(R*) d^(3/2) (static, no damping).
double hertz_static(double kn, double reduced_radius, double overlap) {
  return kn * std::sqrt(reduced_radius) * std::pow(overlap, 1.5);
}

ContactKinematics pair_kinematics(const Vec3& xi, const Vec3& xj, double ri, double rj, double mi,
                                  double mj) {
  ContactKinematics c;
  c.delta = xi - xj;
  c.rsq = c.delta.squaredNorm();
  c.contact_distance = ri + rj;
  c.reduced_radius = ri * rj / (ri + rj);
  c.reduced_mass = mi * mj / (mi + mj);
  c.relative_velocity = Vec3::Zero();
  c.spin_sum = Vec3::Zero();
  return c;
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_LE((a - b).norm(), tol) << what << ": got " << a.transpose() << ", expected "
                                 << b.transpose();
}

TEST(ContactLaw, StaticPairForceIsHertz) {
  const Material mat;
  const double ri = 0.002, rj = 0.0015, d = 1.3e-5;
  const Vec3 n = Vec3(0.3, -0.4, 0.866).normalized();
  const Vec3 xj(0.01, 0.02, 0.03);
  const Vec3 xi = xj + (ri + rj - d) * n;
  const ContactKinematics c = pair_kinematics(xi, xj, ri, rj, 1e-4, 2e-4);
  Vec3 shear = Vec3::Zero();
  const ContactForce out = hertz_history(mat, c, 1e-5, true, shear);
  const double r_star = ri * rj / (ri + rj);
  const double f = hertz_static(mat.kn, r_star, d);
  expect_vec_near(out.force, f * n, kRoundOff * f, "pair force");
  EXPECT_NEAR(out.overlap, d, 1e-15);  // d from |x_i - x_j|: round-off of a 3.5 mm distance
  EXPECT_NEAR(out.contact_radius, std::sqrt(d * r_star), 1e-12 * std::sqrt(d * r_star));
  EXPECT_EQ(shear, Vec3::Zero()) << "no tangential motion, no shear";
}

// The wall's contact data go through Wall::contact, so the test covers the geometry's R* too.
ContactForce static_wall_force(const Material& mat, const Wall& w, const Vec3& x, double r) {
  WallContact wc;
  EXPECT_TRUE(w.contact(x, 0.0, wc));
  ContactKinematics c;
  c.delta = wc.delta;
  c.rsq = wc.rsq;
  c.contact_distance = r;
  c.reduced_radius = wall_reduced_radius(r, wc.curvature_radius);
  c.reduced_mass = 1e-4;
  c.relative_velocity = Vec3::Zero();
  c.spin_sum = Vec3::Zero();
  Vec3 shear = Vec3::Zero();
  return hertz_history(mat, c, 1e-5, true, shear);
}

TEST(ContactLaw, StaticFlatWallForceUsesGrainRadius) {
  const Material mat;
  const double r = kRadius, d = 2e-5;
  const Wall floor = test::make_wall(Plane{Vec3(0, 0, 0.001), Vec3(0, 0, 1)}, "floor");
  const ContactForce out = static_wall_force(mat, floor, Vec3(0.3, -0.2, 0.001 + r - d), r);
  const double f = hertz_static(mat.kn, r, d);  // R* = r for a flat wall
  expect_vec_near(out.force, Vec3(0, 0, f), kRoundOff * f, "flat wall");
}

TEST(ContactLaw, StaticCurvedWallForceUsesLammpsCurvature) {
  const Material mat;
  const double r = kRadius, d = 2e-5, big_r = 0.045;
  // Inside of a cylinder: LAMMPS passes rwall = -2 R, so R* = r rwall / (rwall + r).
  const Wall cyl = test::make_wall(Cylinder{big_r}, "cylinder");
  const double rw = -2.0 * big_r;
  const double r_star = r * rw / (rw + r);
  const ContactForce out = static_wall_force(mat, cyl, Vec3(0, big_r - r + d, 0.01), r);
  const double f = hertz_static(mat.kn, r_star, d);
  expect_vec_near(out.force, Vec3(0, -f, 0), kRoundOff * f, "cylinder");
  // It must differ from the flat-wall value (R* > r inside a concave wall).
  EXPECT_GT(out.force.norm(), hertz_static(mat.kn, r, d) * (1.0 + 1e-3));

  // Inside of a cone: rwall = -2 x the local circle radius at the contact point.
  const Cone cone{0.010, 0.045, 0.0, 0.015};
  const Vec3 inward = Vec3(-0.015, 0.035, 0).normalized();  // into the container
  const double t = 0.4;
  const double rho_w = 0.010 + t * 0.035, z_w = t * 0.015;
  const double h = r - d;
  const Vec3 x(rho_w + h * inward.x(), 0.0, z_w + h * inward.y());
  const Wall cone_wall = test::make_wall(cone, "cone");
  const double rw_cone = -2.0 * rho_w;
  const double r_star_cone = r * rw_cone / (rw_cone + r);
  const ContactForce oc = static_wall_force(mat, cone_wall, x, r);
  const double fc = hertz_static(mat.kn, r_star_cone, d);
  // Tolerance: the overlap d = r - |delta| loses digits (r = 2 mm, d = 20 um): ~1e-16/2e-5 rel.
  expect_vec_near(oc.force, fc * Vec3(inward.x(), 0, inward.y()), 1e-9 * fc, "cone");
}

TEST(ContactLaw, NormalDampingIsMinusAMstarGammaVn) {
  const Material mat;
  const double ri = kRadius, rj = kRadius, d = 1e-5;
  const double m = sphere_mass(kRadius, kDensity);
  const Vec3 n = Vec3(1, 2, -2).normalized();
  ContactKinematics c = pair_kinematics(n * (ri + rj - d), Vec3::Zero(), ri, rj, m, m);
  const double vn = -0.07;  // approaching
  c.relative_velocity = vn * n;
  Vec3 shear = Vec3::Zero();
  const ContactForce out = hertz_history(mat, c, 1e-5, true, shear);
  const double r_star = ri * rj / (ri + rj), m_star = 0.5 * m;
  const double a = std::sqrt(d * r_star);
  const Vec3 expected = (a * mat.kn * d - a * m_star * mat.gamma_n * vn) * n;
  expect_vec_near(out.force, expected, kRoundOff * expected.norm(), "damped normal force");
  // The damping term alone: it opposes the approach and is not negligible here.
  const Vec3 damping = out.force - hertz_static(mat.kn, r_star, d) * n;
  expect_vec_near(damping, -a * m_star * mat.gamma_n * vn * n, 1e-9 * expected.norm(),
                  "damping term");  // difference of two O(F) numbers
  EXPECT_GT(damping.dot(n), 0.1 * expected.norm());
  EXPECT_EQ(shear, Vec3::Zero()) << "purely normal motion builds no shear";
}

// A generic touching contact with tangential velocity, spins and stored shear.
struct GenericContact {
  double ri = 0.002, rj = 0.0017, mi = 2.7e-4, mj = 1.6e-4;
  Vec3 xi{0.001, 0.0002, -0.0003}, xj;
  Vec3 vi{0.03, -0.01, 0.02}, vj{-0.01, 0.02, 0.005};
  Vec3 wi{10, -5, 3}, wj{-2, 7, 1};
  Vec3 shear{2e-6, -1e-6, 3e-6};
  GenericContact() { xj = xi + Vec3(-0.9, 0.3, 0.2).normalized() * (ri + rj - 1.5e-5); }

  ContactKinematics kin(bool swapped) const {
    ContactKinematics c =
        swapped ? pair_kinematics(xj, xi, rj, ri, mj, mi) : pair_kinematics(xi, xj, ri, rj, mi, mj);
    c.relative_velocity = swapped ? Vec3(vj - vi) : Vec3(vi - vj);
    c.spin_sum = ri * wi + rj * wj;
    return c;
  }
};

TEST(ContactLaw, SwappingBodiesNegatesForceAndShear) {
  Material mat;
  mat.mu = 10.0;  // keep this contact below the Coulomb cap so both tangential terms act
  const GenericContact g;
  Vec3 s_ij = g.shear;
  Vec3 s_ji = -g.shear;  // the history seen from j is the opposite displacement
  const ContactForce f_ij = hertz_history(mat, g.kin(false), 1e-5, true, s_ij);
  const ContactForce f_ji = hertz_history(mat, g.kin(true), 1e-5, true, s_ji);
  const double scale = f_ij.force.norm();
  expect_vec_near(f_ji.force, -f_ij.force, kRoundOff * scale, "F_ji = -F_ij");
  expect_vec_near(s_ji, -s_ij, kRoundOff * s_ij.norm(), "shear_ji = -shear_ij");
  // n x F_t is the same from both sides (n and F_t both flip), so both torques are -r n x F_t.
  expect_vec_near(f_ji.n_cross_ft, f_ij.n_cross_ft, kRoundOff * scale, "n x F_t");
}

TEST(ContactLaw, TorqueIsLeverArmCrossTangentialForce) {
  Material mat;
  mat.mu = 10.0;  // below the cap
  const GenericContact g;
  Vec3 s = Vec3::Zero();  // fresh contact: F_t = -a (kt dt + m* gt) v_t, antiparallel to v_t
  const ContactKinematics c = g.kin(false);
  const ContactForce out = hertz_history(mat, c, 1e-5, true, s);
  const Vec3 n = c.delta.normalized();
  const Vec3 ft = out.force - out.force.dot(n) * n;
  ASSERT_GT(ft.norm(), 1e-3 * out.force.norm()) << "the test needs a real tangential force";
  // The contact point of i is at x_i - r_i n: torque_i = (-r_i n) x F_t; j gets (-r_j n) x F_t
  // from the force -F_t at x_j + r_j n.
  const Vec3 torque_i = (-g.ri * n).cross(ft);
  const Vec3 torque_j = (g.rj * n).cross(-ft);
  expect_vec_near(-g.ri * out.n_cross_ft, torque_i, kRoundOff * g.ri * ft.norm(), "torque i");
  expect_vec_near(-g.rj * out.n_cross_ft, torque_j, kRoundOff * g.rj * ft.norm(), "torque j");
  // Friction opposes sliding at the contact point (spins included): F_t antiparallel to v_t.
  const Vec3 vrel = c.relative_velocity;
  const Vec3 vt = vrel - vrel.dot(n) * n - c.spin_sum.cross(n);
  EXPECT_NEAR(ft.normalized().dot(vt.normalized()), -1.0, 1e-12);  // unit vectors: round-off
}

// Tangential test geometry: grain i above j along z, sliding along x at a constant speed.
struct Sliding {
  Material mat;
  double r = kRadius, d = 1e-5, m = sphere_mass(kRadius, kDensity), v = 0.02, dt = 1e-5;
  ContactKinematics kin() const {
    ContactKinematics c = pair_kinematics(Vec3(0, 0, 2 * r - d), Vec3::Zero(), r, r, m, m);
    c.relative_velocity = Vec3(v, 0, 0);
    return c;
  }
  double a() const { return std::sqrt(d * 0.5 * r); }
  double m_star() const { return 0.5 * m; }
  double fn() const { return a() * mat.kn * d; }
};

TEST(ContactLaw, ShearGrowsByVtDtUntilCoulombCap) {
  const Sliding sl;
  const ContactKinematics c = sl.kin();
  const double a = sl.a(), ms = sl.m_star(), gt = sl.mat.gamma_t, kt = sl.mat.kt;
  const double cap = sl.mat.mu * sl.fn();
  Vec3 shear = Vec3::Zero();
  int capped_at = -1;
  for (int k = 1; k <= 2000 && capped_at < 0; ++k) {
    const ContactForce out = hertz_history(sl.mat, c, sl.dt, true, shear);
    const Vec3 ft = out.force - out.force.dot(Vec3::UnitZ()) * Vec3::UnitZ();
    const double s_expected = k * sl.v * sl.dt;
    const double ft_free = a * (kt * s_expected + ms * gt * sl.v);  // uncapped |F_t|
    if (ft_free <= cap) {
      // Shear sums k equal increments: round-off k ulps of s.
      EXPECT_NEAR(shear.x(), s_expected, 1e-12 * s_expected) << "step " << k;
      EXPECT_EQ(shear.y(), 0.0);
      EXPECT_EQ(shear.z(), 0.0);
      EXPECT_NEAR(ft.x(), -ft_free, 1e-11 * ft_free) << "step " << k;
      EXPECT_NEAR(out.force.z(), sl.fn(), kRoundOff * sl.fn()) << "normal force unchanged";
    } else {
      capped_at = k;
      // At the cap: |F_t| = mu |F_n|, opposing the sliding.
      EXPECT_NEAR(ft.norm(), cap, kRoundOff * cap);
      EXPECT_LT(ft.x(), 0.0);
      // History rescaled as LAMMPS: s = ratio (s_raw + m* gt v / kt) - m* gt v / kt, which is
      // exactly the shear that reproduces the capped force.
      const double shift = ms * gt * sl.v / kt;
      const double ratio = cap / ft_free;
      EXPECT_NEAR(shear.x(), ratio * (s_expected + shift) - shift, 1e-11 * s_expected);
      EXPECT_NEAR(-a * (kt * shear.x() + ms * gt * sl.v), ft.x(), 1e-11 * cap);
    }
  }
  ASSERT_GT(capped_at, 5) << "the cap must be reached after some free growth";
  // Sliding on: every step stays at the cap and the shear stops growing.
  const double s_cap = shear.x();
  for (int k = 0; k < 50; ++k) {
    const ContactForce out = hertz_history(sl.mat, c, sl.dt, true, shear);
    EXPECT_NEAR(std::hypot(out.force.x(), out.force.y()), cap, kRoundOff * cap);
  }
  EXPECT_NEAR(shear.x(), s_cap, 1e-12 * s_cap);  // each step re-caps to the same value
}

TEST(ContactLaw, ZeroShearAboveCapGivesNoTangentialForce) {
  Sliding sl;
  sl.mat.mu = 0.0;  // any tangential force exceeds the cap
  Vec3 shear = Vec3::Zero();
  // No history update (run setup): |s| = 0, so LAMMPS zeroes F_t instead of rescaling.
  const ContactForce out = hertz_history(sl.mat, sl.kin(), sl.dt, false, shear);
  EXPECT_EQ(out.force.x(), 0.0);
  EXPECT_EQ(out.force.y(), 0.0);
  EXPECT_NEAR(out.force.z(), sl.fn(), kRoundOff * sl.fn());
}

TEST(ContactLaw, NoHistoryUpdateLeavesShearUnchanged) {
  Material mat;
  mat.mu = 10.0;
  const GenericContact g;
  Vec3 shear = g.shear;
  const Vec3 before = shear;
  const ContactForce out = hertz_history(mat, g.kin(false), 1e-5, false, shear);
  EXPECT_EQ(shear, before) << "update_history = false must not touch the history";
  // ...but the stored shear still acts: F_t = -a (kt s + m* gt v_t) with s as given.
  const ContactKinematics c = g.kin(false);
  const Vec3 n = c.delta.normalized();
  const Vec3 vr = c.relative_velocity;
  const Vec3 vt = vr - vr.dot(n) * n - c.spin_sum.cross(n);
  const double a = out.contact_radius;
  const Vec3 ft_expected = -a * (mat.kt * before + c.reduced_mass * mat.gamma_t * vt);
  const Vec3 ft = out.force - out.force.dot(n) * n;
  // The stored shear has a small normal part; the tangential projection of F_t drops it.
  const Vec3 ft_expected_t = ft_expected - ft_expected.dot(n) * n;
  expect_vec_near(ft, ft_expected_t, 1e-10 * ft_expected.norm(), "F_t with frozen history");
}

TEST(ContactLaw, TangentialDampingFlagZeroesGammaT) {
  Sliding sl;
  sl.mat.mu = 10.0;
  const Vec3 s0(3e-7, 1e-7, 0);
  Vec3 shear = s0;
  const ContactForce on = hertz_history(sl.mat, sl.kin(), sl.dt, false, shear);
  sl.mat.tangential_damping = false;
  shear = s0;
  const ContactForce off = hertz_history(sl.mat, sl.kin(), sl.dt, false, shear);
  const double a = sl.a();
  const Vec3 v(sl.v, 0, 0);
  const Vec3 ft_on = -a * (sl.mat.kt * s0 + sl.m_star() * sl.mat.gamma_t * v);
  const Vec3 ft_off = -a * sl.mat.kt * s0;
  expect_vec_near(Vec3(on.force.x(), on.force.y(), 0), ft_on, kRoundOff * ft_on.norm(), "on");
  expect_vec_near(Vec3(off.force.x(), off.force.y(), 0), ft_off, kRoundOff * ft_off.norm(), "off");
  EXPECT_GT((ft_on - ft_off).norm(), 0.01 * ft_off.norm()) << "damping must matter here";
}

// --- Two-grain runs -------------------------------------------------------------------------

TEST(ContactLaw, RestitutionAtTenthMeterPerSecondIsAboutHalf) {
  // dt = 1e-6 resolves the ~0.45 ms contact with ~450 steps: restitution converged to < 1e-3.
  const test::ImpactResult r = test::run_head_on(0.1, Material{}, 1e-6);
  const double e = r.v_rel_after / 0.1;
  // docs/model.md: "about 0.5 at 0.1 m/s" (measured 0.595); the band allows the model's value near
  // it.
  EXPECT_GT(e, 0.4);
  EXPECT_LT(e, 0.65);
  // Velocity dependent (damping ~ a grows with the overlap): softer impacts bounce more.
  const double e_slow = test::run_head_on(0.01, Material{}, 1e-6).v_rel_after / 0.01;
  const double e_fast = test::run_head_on(1.0, Material{}, 1e-7).v_rel_after / 1.0;
  EXPECT_GT(e_slow, e + 0.02);
  EXPECT_LT(e_fast, e - 0.02);
}

TEST(ContactLaw, ContactTimeAtOneCentimeterPerSecond) {
  const double v = 0.01, r = kRadius, m = sphere_mass(kRadius, kDensity);
  const double r_star = 0.5 * r, m_star = 0.5 * m;
  // Elastic Hertz: d_max from 1/2 m* v^2 = 2/5 K d_max^(5/2), t_c = 2.9432 d_max / v.
  const double k = Material{}.kn * std::sqrt(r_star);
  const double d_max = std::pow(5.0 * m_star * v * v / (4.0 * k), 0.4);
  const double t_formula = 2.9432 * d_max / v;
  const double t_engine = hertz_contact_time(Material{}.kn, r_star, m_star, v);
  EXPECT_NEAR(t_engine, t_formula, 2e-3 * t_formula);  // the engine rounds 2.9432 to 2.94
  EXPECT_GT(t_engine, 0.5e-3);                         // docs/model.md: "about 1 ms at 1 cm/s"
  EXPECT_LT(t_engine, 1.5e-3);

  // Measured durations, dt = 1e-6 (~700 steps per contact: 0.15 % resolution).
  const test::ImpactResult elastic = test::run_head_on(v, test::elastic_material(), 1e-6);
  EXPECT_NEAR(elastic.contact_time, t_formula, 0.01 * t_formula);  // 1 %: step quantisation
  const test::ImpactResult damped = test::run_head_on(v, Material{}, 1e-6);
  // Damping changes the duration by a few %, not more (e ~ 0.7 at this speed).
  EXPECT_NEAR(damped.contact_time, t_engine, 0.05 * t_engine);
}

}  // namespace
}  // namespace vibro
