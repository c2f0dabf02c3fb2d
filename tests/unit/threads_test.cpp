// Threaded steps: every sum is formed in the serial step's order, so a run gives the same bits
// for any thread count (a chaotic dense bed would amplify any reordering of a force sum to a
// visible difference within these 1500 steps, so bitwise equality really tests the order).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/thread_choice.hpp"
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
  sim->set_adaptive_threads(false);  // really step with `threads`
  return sim;
}

TEST(Threads, MoreThreadsAreKeptOnlyWhenClearlyFaster) {
  EXPECT_TRUE(more_threads_pay(0.90e-4, 1.0e-4));
  EXPECT_FALSE(more_threads_pay(0.96e-4, 1.0e-4));  // within the 5 % margin: timing noise
  EXPECT_FALSE(more_threads_pay(1.0e-4, 1.0e-4));
  EXPECT_FALSE(more_threads_pay(2.6e-4, 1.5e-4));   // the bench scene's measured probe
  EXPECT_FALSE(more_threads_pay(std::nan(""), 1.0e-4));
  EXPECT_FALSE(more_threads_pay(1.0e-4, std::nan("")));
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

TEST(Threads, AnyThreadCountGivesTheSameBits) {
  auto one = make(1);
  one->run(1500);
  for (int threads : {2, 3}) {
    auto many = make(threads);
    ASSERT_EQ(many->threads(), threads);
    many->run(1500);
    for (std::size_t i = 0; i < one->particles().size(); ++i) {
      ASSERT_EQ(one->particles().x[i], many->particles().x[i]) << threads << " threads, grain " << i;
      ASSERT_EQ(one->particles().v[i], many->particles().v[i]) << threads << " threads, grain " << i;
      ASSERT_EQ(one->particles().omega[i], many->particles().omega[i])
          << threads << " threads, grain " << i;
    }
    // The ledger's sums too (per-grain terms added in grain order).
    EXPECT_EQ(one->ledger().work_pair, many->ledger().work_pair);
    EXPECT_EQ(one->ledger().work_wall_contact, many->ledger().work_wall_contact);
    EXPECT_EQ(one->ledger().work_walls_injected, many->ledger().work_walls_injected);
    EXPECT_EQ(one->contact_count(), many->contact_count());
  }
}

TEST(Threads, AdaptiveThreadsTimeBothCountsAndChangeNoBit) {
  auto one = make(1), adaptive = make(2);
  adaptive->set_adaptive_threads(true);
  one->run(1500);
  // 400 steps timed with one thread, 400 with two, then the faster keeps stepping.
  adaptive->run(1500);
  EXPECT_EQ(adaptive->threads(), 2);
  EXPECT_TRUE(adaptive->active_threads() == 1 || adaptive->active_threads() == 2);
  for (std::size_t i = 0; i < one->particles().size(); ++i) {
    ASSERT_EQ(one->particles().x[i], adaptive->particles().x[i]) << "grain " << i;
  }
}

TEST(Threads, SwitchingThreadCountMidRunChangesNoBit) {
  auto straight = make(1), switched = make(2);
  straight->run(900);
  switched->run(300);
  switched->set_threads(1);
  switched->run(300);
  switched->set_threads(3);
  switched->run(300);
  for (std::size_t i = 0; i < straight->particles().size(); ++i) {
    ASSERT_EQ(straight->particles().x[i], switched->particles().x[i]) << "grain " << i;
  }
  EXPECT_EQ(straight->ledger().work_pair, switched->ledger().work_pair);
}

}  // namespace
}  // namespace vibro
