// The flat kernels of the force loop and the kicks must give what the per-grain Vec3 forms they
// replaced give, bit for bit: the contact test's split, the sum of the force parts and the kicks
// with scalar factors against per-component factors. The engine's runs stay equal to the
// LAMMPS-order evaluation only if they do.
#include "engine/detail/force_part_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "core/vec3.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "neighbor/touching_pairs.hpp"

namespace vibro {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<Vec3> random_vectors(std::mt19937_64& rng, std::size_t n, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> out(n);
  for (Vec3& v : out) v = scale * Vec3(u(rng), u(rng), u(rng));
  return out;
}

const double* flat(const std::vector<Vec3>& a) { return a.data()->data(); }

TEST(SplitTouching, MatchesThePairByPairTest) {
  // Grains of radius 2 mm in a 2 cm box: pairs at every distance around contact, and a pair at
  // exactly the contact distance, where the strict < must decide as the pair loop does.
  std::mt19937_64 rng(7);
  const int n = 400;
  std::vector<Vec3> x = random_vectors(rng, n, 0.01);
  x[1] = x[0] + Vec3(0.004, 0.0, 0.0);  // exactly r_i + r_j apart: not touching
  std::vector<int> owner, partner;
  std::vector<double> radsum;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if ((x[i] - x[j]).norm() < 0.006) {
        owner.push_back(i);
        partner.push_back(j);
        radsum.push_back(0.004);
      }
    }
  }
  const int count = static_cast<int>(owner.size());
  ASSERT_GT(count, 200);
  // Chunks at arbitrary boundaries, as the force loop calls it.
  std::vector<int> touching, open;
  for (int e0 = 0; e0 < count; e0 += 97) {
    const int e1 = std::min(e0 + 97, count);
    std::vector<int> t(static_cast<std::size_t>(e1 - e0)), o(t.size());
    const TouchingSplit s = split_touching(e0, e1, owner.data(), partner.data(), radsum.data(),
                                           flat(x), t.data(), o.data());
    EXPECT_EQ(s.touching + s.open, e1 - e0);
    touching.insert(touching.end(), t.begin(), t.begin() + s.touching);
    open.insert(open.end(), o.begin(), o.begin() + s.open);
  }
  std::vector<int> want_touching, want_open;
  for (int e = 0; e < count; ++e) {
    const bool touch = (x[owner[e]] - x[partner[e]]).squaredNorm() < radsum[e] * radsum[e];
    (touch ? want_touching : want_open).push_back(e);
  }
  EXPECT_GT(want_touching.size(), 10u);  // both outcomes occur
  EXPECT_GT(want_open.size(), 10u);
  EXPECT_EQ(touching, want_touching);
  EXPECT_EQ(open, want_open);
}

TEST(ForcePartKernels, SumEqualsTheVec3Expression) {
  std::mt19937_64 rng(11);
  const std::size_t n = 257;
  const auto fp = random_vectors(rng, n, 1e-2), fw = random_vectors(rng, n, 1e-3);
  const auto tp = random_vectors(rng, n, 1e-5), tw = random_vectors(rng, n, 1e-6);
  const Vec3 gravity(0.0, 0.0, -9.81);
  std::vector<double> mass(n), gravity3(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    mass[i] = i % 5 == 0 ? 0.0 : 2.7e-4 * (1.0 + 0.1 * static_cast<double>(i % 7));
    for (int d = 0; d < 3; ++d) gravity3[3 * i + d] = mass[i] * gravity[d];
  }
  std::vector<Vec3> f(n), t(n);
  sum_force_parts_flat(3 * n, f.data()->data(), t.data()->data(), flat(fp), flat(fw),
                       gravity3.data(), flat(tp), flat(tw));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 want_f = fp[i] + fw[i] + mass[i] * gravity;
    const Vec3 want_t = tp[i] + tw[i];
    for (int d = 0; d < 3; ++d) {
      EXPECT_TRUE(same_bits(f[i][d], want_f[d])) << i;
      EXPECT_TRUE(same_bits(t[i][d], want_t[d])) << i;
    }
  }
}

TEST(KickKernels, ScalarFactorsEqualPerComponentFactors) {
  std::mt19937_64 rng(17);
  const std::size_t n = 123, count = 3 * n;
  const auto v0 = random_vectors(rng, n, 0.1), w0 = random_vectors(rng, n, 10.0);
  const auto f0 = random_vectors(rng, n, 1e-2), t0 = random_vectors(rng, n, 1e-5);
  const auto x0 = random_vectors(rng, n, 0.05);
  const double kv = 1e-5 / (2.0 * 2.7e-4), kw = kv / 4e-6 * 2.5;
  const std::vector<double> kv3(count, kv), kw3(count, kw);
  std::vector<double> gravity(count, 0.0);
  for (std::size_t i = 0; i < n; ++i) gravity[3 * i + 2] = -2.7e-4 * 9.81;
  const KickFactors per{kv3.data(), kw3.data(), 0.0, 0.0}, uniform{nullptr, nullptr, kv, kw};
  auto run = [&](const KickFactors& k) {
    std::vector<Vec3> v = v0, w = w0, f = f0, x = x0;
    const unsigned bad1 = kick_drift_flat(count, v.data()->data(), w.data()->data(), flat(f),
                                          flat(t0), k, x.data()->data(), 1e-5);
    const unsigned bad2 = half_kick_flat(count, v.data()->data(), w.data()->data(),
                                         f.data()->data(), flat(t0), k, gravity.data());
    EXPECT_EQ(bad1 | bad2, 0u);
    std::vector<double> out;
    for (const auto* a : {&v, &w, &f, &x}) out.insert(out.end(), flat(*a), flat(*a) + count);
    return out;
  };
  const std::vector<double> a = run(per), b = run(uniform);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same_bits(a[k], b[k])) << k;
  EXPECT_FALSE(same_bits(a[0], v0[0].x()));  // the kicks moved the velocities
}

TEST(KickKernels, LargestSpeedIsTheMaximumOverGrains) {
  std::mt19937_64 rng(19);
  const auto v = random_vectors(rng, 1001, 0.3);
  double want = 0.0;
  for (const Vec3& s : v) want = std::max(want, s.squaredNorm());
  EXPECT_TRUE(same_bits(max_speed_sq_flat(v.size(), flat(v), 0.0), want));
  EXPECT_TRUE(same_bits(max_speed_sq_flat(v.size(), flat(v), 10.0), 10.0));  // the floor
}

}  // namespace
}  // namespace vibro
