// Threaded steps: every sum is formed in the serial step's order, so a run gives the same bits
// for any thread count (a chaotic dense bed would amplify any reordering of a force sum to a
// visible difference within these 1500 steps, so bitwise equality really tests the order).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "engine/thread_choice.hpp"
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
  auto sim = scenes::build_scene(config::parse_dem_config(kBox, ".")).sim;
  sim->set_threads(threads);
  sim->set_adaptive_threads(false);  // really step with `threads`
  return sim;
}

TEST(Threads, MoreThreadsAreKeptOnlyWhenClearlyFaster) {
  EXPECT_TRUE(more_threads_pay(0.90e-4, 1.0e-4));
  EXPECT_FALSE(more_threads_pay(0.96e-4, 1.0e-4));  // within the 5 % margin: timing noise
  EXPECT_FALSE(more_threads_pay(1.0e-4, 1.0e-4));
  EXPECT_FALSE(more_threads_pay(2.6e-4, 1.5e-4));  // the bench scene's measured probe
  EXPECT_FALSE(more_threads_pay(std::nan(""), 1.0e-4));
  EXPECT_FALSE(more_threads_pay(1.0e-4, std::nan("")));
}

TEST(Threads, FixedThreadCountIsBitwiseReproducible) {
  auto a = make(2), b = make(2);
  a->run(1500);
  b->run(1500);
  EXPECT_EQ(a->multithreaded_steps(), 1500);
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
      ASSERT_EQ(one->particles().x[i], many->particles().x[i])
          << threads << " threads, grain " << i;
      ASSERT_EQ(one->particles().v[i], many->particles().v[i])
          << threads << " threads, grain " << i;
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
  // A warm-up of 100 steps and 300 timed with one thread, the same with two, the same with one
  // (1200 steps); then the faster keeps stepping.
  adaptive->run(1500);
  EXPECT_EQ(adaptive->threads(), 2);
  EXPECT_TRUE(adaptive->active_threads() == 1 || adaptive->active_threads() == 2);
  // The probe's 400 steps with two threads, then 300 more if two were chosen; fewer if two
  // threads were far slower (a loaded machine) and dropped early.
  if (adaptive->active_threads() == 2) {
    EXPECT_EQ(adaptive->multithreaded_steps(), 700);
  } else {
    EXPECT_GE(adaptive->multithreaded_steps(), 1);
    EXPECT_LE(adaptive->multithreaded_steps(), 400);
  }
  EXPECT_EQ(one->multithreaded_steps(), 0);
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

// The rheometer: a vane and a glued lid whose members are partners of grains in every range, a
// lid that carries a wall, the drive's power.
const char* kRheometer = R"(
scene:
  kind: rheometer
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  prepare: {settle_time: 0.03, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.01, lid_settle_time: 0.02}
  amplitude: 5.8e-5
  frequency: 100
  pressure: 92
  torque: 0.006
time: {dt: 1.0e-5, transient: 0.005, measure: 0.005}
output: {energy: true}
seed: 2
)";

TEST(Threads, ShareOfEachThreadChangesNoBitWithBodies) {
  // Any partition of the particles gives the same bits: the cross pairs (grain-grain at the
  // cut, grain-vane across every range) are added in the serial order wherever the cut lies,
  // also with a range that holds no grain at all. With the ledger the force parts are kept
  // apart and summed per grain; without it each range forms its forces in place (pairs, then
  // walls), as one thread does, and a switch of the count mid-run changes nothing either.
  for (const bool ledger : {true, false}) {
    std::string yaml = kRheometer;
    if (!ledger) yaml.replace(yaml.find("energy: true"), 12, "energy: false");
    auto run_with = [&](int threads, const std::vector<double>& shares) {
      auto sim =
          scenes::build_scene(config::parse_dem_config(yaml, "."));  // prepared on one thread
      sim->set_threads(threads);
      sim->set_adaptive_threads(false);
      if (!shares.empty()) sim->pin_range_shares(shares);
      sim->run(800);
      return sim;
    };
    auto one = run_with(1, {});
    auto compare = [&](const Simulation& many, const std::string& what) {
      for (std::size_t i = 0; i < one->particles().size(); ++i) {
        ASSERT_EQ(one->particles().x[i], many.particles().x[i]) << what << ", particle " << i;
        ASSERT_EQ(one->particles().v[i], many.particles().v[i]) << what << ", particle " << i;
        ASSERT_EQ(one->particles().omega[i], many.particles().omega[i])
            << what << ", particle " << i;
      }
      EXPECT_EQ(one->ledger().work_pair, many.ledger().work_pair) << what;
      EXPECT_EQ(one->ledger().work_walls_injected, many.ledger().work_walls_injected) << what;
      EXPECT_EQ(one->wall_power(), many.wall_power()) << what;
      EXPECT_EQ(one->contact_count(), many.contact_count()) << what;
    };
    const std::string mode = ledger ? "ledger, " : "no ledger, ";
    for (const auto& [threads, shares] : std::vector<std::pair<int, std::vector<double>>>{
             {2, {0.5, 0.5}}, {2, {0.97, 0.03}}, {2, {1e-6, 1.0}}, {3, {0.2, 0.5, 0.3}}}) {
      auto many = run_with(threads, shares);
      compare(*many, mode + std::to_string(threads) + " threads, first share " +
                         std::to_string(shares[0]));
    }
    auto switched = scenes::build_scene(config::parse_dem_config(yaml, "."));
    switched->set_adaptive_threads(false);
    for (const int threads : {2, 1, 3, 2}) {
      switched->set_threads(threads);
      switched->run(200);
    }
    compare(*switched, mode + "2, 1, 3, 2 threads in turn");
  }
}

TEST(Threads, PinnedSharesAreChecked) {
  auto sim = make(2);
  EXPECT_THROW(sim->pin_range_shares({1.0}), InputError);
  EXPECT_THROW(sim->pin_range_shares({1.0, 0.0}), InputError);
  EXPECT_NO_THROW(sim->pin_range_shares({1.0, 3.0}));
}

}  // namespace
}  // namespace vibro
