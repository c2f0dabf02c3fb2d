// OpenMP force loops: for a fixed thread count the run is bitwise reproducible; different
// thread counts differ only by the order of force sums (round-off), so trajectories agree to
// round-off amplified over a short chaotic stretch.
#include <gtest/gtest.h>

#include <cmath>

#include "io/dem_config.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

const char* kBox = R"(
scene:
  kind: shaken_box
  count: 400
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.06}
  settle_time: 0.15
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 1.0e-5, steps: 1}
drive: {amplitude: 2.5e-4, frequency: 50}
seed: 3
)";

std::unique_ptr<Simulation> make(int threads) {
  auto sim = build_scene(io::parse_dem_config(kBox, "."));
  sim->set_threads(threads);
  return sim;
}

TEST(Threads, FixedThreadCountIsBitwiseReproducible) {
  auto a = make(2), b = make(2);
  a->run(1500);
  b->run(1500);
  for (std::size_t i = 0; i < a->particles().size(); ++i) {
    ASSERT_EQ(a->particles().x[i], b->particles().x[i]) << "grain " << i;
    ASSERT_EQ(a->particles().omega[i], b->particles().omega[i]) << "grain " << i;
  }
  EXPECT_EQ(a->ledger().work_walls_injected, b->ledger().work_walls_injected);
}

TEST(Threads, TwoThreadsAgreeWithOneToRoundOff) {
  auto one = make(1), two = make(2);
  ASSERT_EQ(two->threads() > 1, true) << "built without OpenMP?";
  one->run(1500);
  two->run(1500);
  double max_dx = 0.0;
  for (std::size_t i = 0; i < one->particles().size(); ++i) {
    max_dx = std::max(max_dx, (one->particles().x[i] - two->particles().x[i]).norm());
  }
  std::cout << "1 vs 2 threads after 1500 steps: max |dx| = " << max_dx << " m\n";
  // Sums in another order differ by ~1e-16 relative per step; over 1500 steps of a dense
  // bed LAMMPS' own round-off divergence stays below 1e-14 m (reference/lammps/shaken_bed_500).
  // 1e-11 m allows 1000x that, and is still 1e-8 of a grain radius.
  EXPECT_LT(max_dx, 1e-11);
  EXPECT_GT(max_dx, 0.0);  // the threaded path really ran (different summation order)
}

}  // namespace
}  // namespace vibro
