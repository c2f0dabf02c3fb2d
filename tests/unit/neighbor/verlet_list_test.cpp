// The Verlet list against a brute-force O(n^2) search on random polydisperse packings through
// many rebuilds, the carry-over of the tangential history, and the simulation's independence of
// the skin (the list only changes which non-touching pairs are visited).
#include "neighbor/verlet_list.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <utility>

#include "engine/simulation.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

using Pair = std::pair<int, int>;

std::set<Pair> brute_force(const std::vector<Vec3>& x, const std::vector<double>& r, double skin) {
  std::set<Pair> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double cut = r[i] + r[j] + skin;
      if ((x[i] - x[j]).squaredNorm() < cut * cut) {
        out.emplace(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  return out;
}

std::set<Pair> listed(const VerletList& list, std::size_t n) {
  std::set<Pair> out;
  for (std::size_t i = 0; i < n; ++i) {
    int prev = -1;
    for (int k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.partner(k);
      EXPECT_GT(j, static_cast<int>(i)) << "half list: partners above i";
      EXPECT_GT(j, prev) << "partners sorted, no duplicates";
      prev = j;
      out.emplace(static_cast<int>(i), j);
    }
  }
  return out;
}

// A marker the history of pair (i, j) can be recognised by.
Vec3 marker(int i, int j) { return Vec3(i + 1, j + 1, 0.5 * (i + j)); }

struct Packing {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Packing random_packing(std::mt19937_64& rng, int n, double box, double rmin, double rmax) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  for (int i = 0; i < n; ++i) {
    p.x.emplace_back(box * u(rng), box * u(rng), 0.5 * box * u(rng));
    p.r.push_back(rmin + (rmax - rmin) * u(rng));
  }
  return p;
}

TEST(VerletList, MatchesBruteForceAndCarriesHistoryThroughRebuilds) {
  std::mt19937_64 rng(12345);
  // 500 grains of radius 1-3 mm in a 4 x 4 x 2 cm box: dense enough for ~thousands of pairs.
  Packing p = random_packing(rng, 500, 0.04, 0.001, 0.003);
  const double skin = 0.001;
  VerletList list;
  list.build(p.x, p.r, skin);
  std::normal_distribution<double> step(0.0, 0.0004);
  std::size_t carried_total = 0, fresh_total = 0;
  for (int round = 0; round < 40; ++round) {
    const std::set<Pair> expected = brute_force(p.x, p.r, skin);
    ASSERT_EQ(listed(list, p.x.size()), expected) << "round " << round;
    ASSERT_GT(expected.size(), 500u) << "the packing must have many pairs to be a test";
    // Mark every pair's history, move the grains, rebuild.
    std::set<Pair> before;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      for (int k = list.begin(i); k < list.end(i); ++k) {
        list.shear(k) = marker(static_cast<int>(i), list.partner(k));
        before.emplace(static_cast<int>(i), list.partner(k));
      }
    }
    for (auto& xi : p.x) xi += Vec3(step(rng), step(rng), step(rng));
    list.build(p.x, p.r, skin);
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      for (int k = list.begin(i); k < list.end(i); ++k) {
        const int j = list.partner(k);
        if (before.count({static_cast<int>(i), j})) {
          ASSERT_EQ(list.shear(k), marker(static_cast<int>(i), j)) << "pair " << i << "," << j;
          ++carried_total;
        } else {
          ASSERT_EQ(list.shear(k), Vec3::Zero()) << "new pair " << i << "," << j;
          ++fresh_total;
        }
      }
    }
  }
  // Both branches must have been exercised many times.
  EXPECT_GT(carried_total, 10000u);
  EXPECT_GT(fresh_total, 100u);
  EXPECT_EQ(list.build_count(), 41);
}

TEST(VerletList, SparseAndDegenerateLayouts) {
  std::mt19937_64 rng(7);
  // Grains spread over 10 m: the grid must grow its cells to stay O(n) and still be exact.
  Packing sparse = random_packing(rng, 300, 10.0, 0.001, 0.002);
  // Plant a few close pairs so the answer is not empty.
  for (int k = 0; k < 20; ++k) {
    sparse.x.push_back(sparse.x[k] + Vec3(0.0025, 0.0, 0.0));
    sparse.r.push_back(0.001);
  }
  VerletList list;
  list.build(sparse.x, sparse.r, 0.0005);
  const auto expected = brute_force(sparse.x, sparse.r, 0.0005);
  EXPECT_GE(expected.size(), 20u);
  EXPECT_EQ(listed(list, sparse.x.size()), expected);

  // All grains in a plane (zero extent along z) and a single grain.
  Packing flat = random_packing(rng, 200, 0.03, 0.001, 0.002);
  for (auto& xi : flat.x) xi.z() = 0.0;
  list.build(flat.x, flat.r, 0.001);
  EXPECT_EQ(listed(list, flat.x.size()), brute_force(flat.x, flat.r, 0.001));
  list.build({Vec3(1, 2, 3)}, {0.001}, 0.001);
  EXPECT_EQ(list.pair_count(), 0u);
  list.build({}, {}, 0.001);
  EXPECT_EQ(list.pair_count(), 0u);
}

// A small shaken-free bed falling onto a floor: the skin only decides which non-touching pairs
// are visited, and partners are sorted, so forces sum in the same order and trajectories agree
// bit for bit whatever the skin (history survives the extra rebuilds).
TEST(VerletList, TrajectoryIndependentOfSkin) {
  auto make = [](double skin) {
    SimulationSetup s;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = test::kRadius, m = test::sphere_mass(r, test::kDensity);
    int id = 1;
    for (int iz = 0; iz < 4; ++iz) {
      for (int iy = 0; iy < 4; ++iy) {
        for (int ix = 0; ix < 4; ++ix) {
          const Vec3 x(ix * 2.05 * r, iy * 2.05 * r, r + 1e-4 + iz * 2.05 * r);
          s.particles.add(id++, x, 0.2 * Vec3(u(rng), u(rng), u(rng)), Vec3::Zero(), r, m);
        }
      }
    }
    s.walls.push_back(test::make_wall(Plane{Vec3::Zero(), Vec3::UnitZ()}, "floor"));
    s.skin_m = skin;
    return s;
  };
  Simulation thin(make(1e-4));
  Simulation thick(make(4e-3));
  thin.setup();
  thick.setup();
  thin.run(3000);
  thick.run(3000);
  EXPECT_GT(thin.neighbor_builds(), 5 * thick.neighbor_builds()) << "skins must differ in effect";
  EXPECT_GT(thin.contact_count(), 10) << "the bed must be in contact";
  for (std::size_t i = 0; i < thin.particles().size(); ++i) {
    // Same operations in the same order: identical to the last bit.
    ASSERT_EQ(thin.particles().x[i], thick.particles().x[i]) << "grain " << i;
    ASSERT_EQ(thin.particles().omega[i], thick.particles().omega[i]) << "grain " << i;
  }
}

}  // namespace
}  // namespace vibro
