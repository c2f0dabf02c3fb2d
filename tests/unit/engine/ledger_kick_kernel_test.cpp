// The ledger's kick (one pass: force sum, kick, ledger products) must leave the state with the
// bits of the passes it replaces (sum_force_parts_flat, then half_kick_flat), give the ledger's
// works within the round-off of a different summation order, skip body members, and sum the
// same lanes whether it accumulates in one call, in pieces, or stores the products for the
// threads to sum later (the ledger then does not depend on the thread count).
#include "engine/detail/ledger_kick_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/vec3.hpp"
#include "engine/detail/force_part_kernels.hpp"

namespace vibro {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> random_flat(std::mt19937_64& rng, std::size_t count, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> out(count);
  for (double& x : out) x = scale * u(rng);
  return out;
}

const KickFactors kUniform{nullptr, nullptr, 1e-5 / (2.0 * 2.7e-4), 2.5e-5 / (2.0 * 2.7e-4 * 4e-6)};
const double kGravityZ = -2.7e-4 * 9.81;

// One step's arrays for n grains (the rheometer's scales: m/s, rad/s, N, N m), as the second
// kick finds them: vp, wp the step's first velocities, f, t the force and torque the first half
// kick used (F', T'), v = vp + kv F' and w = wp + kw T' after it.
struct Step {
  std::size_t n, count;
  std::vector<double> v, w, f, t, vp, wp, fp, fpp, tp, tpp, fw, fwp, tw, twp, g, free;
  Step(std::size_t n_grains, unsigned seed) : n(n_grains), count(3 * n_grains) {
    std::mt19937_64 rng(seed);
    vp = random_flat(rng, count, 0.1), wp = random_flat(rng, count, 10.0);
    f = random_flat(rng, count, 1e-2), t = random_flat(rng, count, 1e-5);
    fp = random_flat(rng, count, 1e-2), fpp = random_flat(rng, count, 1e-2);
    tp = random_flat(rng, count, 1e-5), tpp = random_flat(rng, count, 1e-5);
    fw = random_flat(rng, count, 1e-3), fwp = random_flat(rng, count, 1e-3);
    tw = random_flat(rng, count, 1e-6), twp = random_flat(rng, count, 1e-6);
    g.assign(count, 0.0), free.assign(count, 1.0);
    for (std::size_t i = 0; i < n; ++i) g[3 * i + 2] = kGravityZ;
    v.resize(count), w.resize(count);
    for (std::size_t c = 0; c < count; ++c) {
      v[c] = vp[c] + kUniform.kv_all * f[c];
      w[c] = wp[c] + kUniform.kw_all * t[c];
    }
  }
  // `uniform_gravity`: m g as three scalars (one grain kind) instead of the stream g.
  LedgerKickArrays arrays(bool masked, bool uniform_gravity = false) {
    LedgerKickArrays a{v.data(),
                       w.data(),
                       f.data(),
                       t.data(),
                       fp.data(),
                       fpp.data(),
                       tp.data(),
                       tpp.data(),
                       fw.data(),
                       fwp.data(),
                       tw.data(),
                       twp.data(),
                       uniform_gravity ? nullptr : g.data(),
                       masked ? free.data() : nullptr};
    a.gravity3[2] = kGravityZ;
    return a;
  }
};

TEST(LedgerKick, StateHasTheBitsOfTheSumAndTheKick) {
  for (const int variant : {0, 1, 2}) {
    const bool per_component = variant == 1, uniform_gravity = variant == 2;
    Step a(101, 3), b(101, 3);
    const std::vector<double> kv(a.count, kUniform.kv_all), kw(a.count, kUniform.kw_all);
    const KickFactors k = per_component ? KickFactors{kv.data(), kw.data(), 0.0, 0.0} : kUniform;
    LedgerLanes lanes;
    EXPECT_EQ(ledger_kick_flat(0, a.count, a.arrays(false, uniform_gravity), k, &lanes, nullptr),
              0u);
    sum_force_parts_flat(b.count, b.f.data(), b.t.data(), b.fp.data(), b.fw.data(), b.g.data(),
                         b.tp.data(), b.tw.data());
    EXPECT_EQ(half_kick_flat(b.count, b.v.data(), b.w.data(), b.f.data(), b.t.data(), k, nullptr),
              0u);
    for (std::size_t c = 0; c < a.count; ++c) {
      ASSERT_TRUE(same_bits(a.f[c], b.f[c]) && same_bits(a.t[c], b.t[c])) << c;
      ASSERT_TRUE(same_bits(a.v[c], b.v[c]) && same_bits(a.w[c], b.w[c])) << c;
      // The previous pair parts are cleared (+0) for the next pair pass to sum into.
      ASSERT_TRUE(same_bits(a.fpp[c], 0.0) && same_bits(a.tpp[c], 0.0)) << c;
    }
  }
}

TEST(LedgerKick, WorksAreThePerGrainSumsWithinTheirRoundOff) {
  // The reference: every product of the old per-grain form, with the step's stored first
  // velocities, summed in long double (64-bit mantissa on x86) over the free grains. A sum of
  // m terms in double is within m eps sum|terms| of the exact sum (recursive summation: each
  // lane adds <= count/24 terms, the 24 lanes are added, a component's two products are added:
  // m <= count/24 + 26); the kernel's first velocity, v - kv F' rounded twice, is within
  // 2 eps |v| of the stored one, which adds at most 2 eps to each term's relative error: m + 2.
  Step s(517, 5);  // not a multiple of 8 grains: the tail is visited too
  for (std::size_t i = 0; i < s.n; i += 7) {
    for (int d = 0; d < 3; ++d) s.free[3 * i + d] = 0.0;  // members: no work booked
  }
  LedgerLanes lanes, lanes_uniform_g;
  Step copy = s;
  const Step before = s;  // the kick clears the previous pair parts
  ledger_kick_flat(0, s.count, s.arrays(true), kUniform, &lanes, nullptr);
  ledger_kick_flat(0, copy.count, copy.arrays(true, true), kUniform, &lanes_uniform_g, nullptr);
  double works[3], works_uniform_g[3];
  ledger_lane_totals(lanes, works);
  ledger_lane_totals(lanes_uniform_g, works_uniform_g);
  // m g as three scalars gives the stream's bits (the same values, the same operations).
  for (int q = 0; q < 3; ++q) EXPECT_TRUE(same_bits(works[q], works_uniform_g[q])) << q;
  long double want[3] = {0, 0, 0}, size[3] = {0, 0, 0};
  for (std::size_t c = 0; c < s.count; ++c) {
    if (s.free[c] == 0.0) continue;
    const long double sv = static_cast<long double>(s.vp[c]) + s.v[c];
    const long double sw = static_cast<long double>(s.wp[c]) + s.w[c];
    const long double terms[3][2] = {{(static_cast<long double>(before.fpp[c]) + s.fp[c]) * sv,
                                      (static_cast<long double>(before.tpp[c]) + s.tp[c]) * sw},
                                     {(static_cast<long double>(s.fwp[c]) + s.fw[c]) * sv,
                                      (static_cast<long double>(s.twp[c]) + s.tw[c]) * sw},
                                     {s.g[c] * sv, 0.0L}};
    for (int q = 0; q < 3; ++q) {
      want[q] += terms[q][0] + terms[q][1];
      size[q] += std::fabs(terms[q][0]) + std::fabs(terms[q][1]);
    }
  }
  const double eps = std::numeric_limits<double>::epsilon();
  const double m = static_cast<double>(s.count) / 24.0 + 28.0;
  for (int q = 0; q < 3; ++q) {
    EXPECT_GT(size[q], 0.0L);
    EXPECT_LE(std::fabs(works[q] - static_cast<double>(want[q])),
              m * eps * static_cast<double>(size[q]))
        << q;
  }
  // The members kept their velocities' kick (factor as given) but booked nothing: with every
  // grain a member the works are zero.
  Step all(64, 9);
  all.free.assign(all.count, 0.0);
  LedgerLanes none;
  ledger_kick_flat(0, all.count, all.arrays(true), kUniform, &none, nullptr);
  ledger_lane_totals(none, works);
  for (int q = 0; q < 3; ++q) EXPECT_TRUE(same_bits(works[q], 0.0)) << q;
}

TEST(LedgerKick, PiecesAndStoredProductsSumTheSameLanes) {
  const std::size_t n = 333;
  Step one(n, 11), pieces(n, 11), stored(n, 11);
  LedgerLanes a, b, c;
  ledger_kick_flat(0, one.count, one.arrays(false), kUniform, &a, nullptr);
  // Pieces at boundaries that are not multiples of 24 components (thread ranges are grains).
  const std::size_t cuts[] = {0, 3 * 5, 3 * 37, 3 * 200, 3 * 201, pieces.count};
  std::vector<double> products(3 * stored.count, std::nan(""));
  for (std::size_t r = 0; r + 1 < std::size(cuts); ++r) {
    ledger_kick_flat(cuts[r], cuts[r + 1], pieces.arrays(false), kUniform, &b, nullptr);
    // The threads' order: the later ranges first.
    const std::size_t q = std::size(cuts) - 2 - r;
    ledger_kick_flat(cuts[q], cuts[q + 1], stored.arrays(false), kUniform, nullptr,
                     products.data());
  }
  ledger_lanes_of_products(stored.count, products.data(), c);
  for (std::size_t l = 0; l < kLedgerLanes; ++l) {
    EXPECT_TRUE(same_bits(a.pair[l], b.pair[l]) && same_bits(a.pair[l], c.pair[l])) << l;
    EXPECT_TRUE(same_bits(a.wall[l], b.wall[l]) && same_bits(a.wall[l], c.wall[l])) << l;
    EXPECT_TRUE(same_bits(a.gravity[l], b.gravity[l]) && same_bits(a.gravity[l], c.gravity[l]))
        << l;
  }
  for (std::size_t k = 0; k < one.count; ++k) {
    ASSERT_TRUE(same_bits(one.v[k], stored.v[k]) && same_bits(one.v[k], pieces.v[k])) << k;
  }
}

TEST(LedgerKick, ReportsANonFiniteVelocity) {
  Step s(40, 13);
  s.fp[61] = std::numeric_limits<double>::infinity();
  LedgerLanes lanes;
  EXPECT_NE(ledger_kick_flat(0, s.count, s.arrays(false), kUniform, &lanes, nullptr), 0u);
}

}  // namespace
}  // namespace vibro
