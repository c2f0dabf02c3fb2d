// The pruned pair list is exact: a pair left out cannot touch before the next prune, so the
// margin (neighbor.prune_margin, or the automatic one from dt) changes when the list is pruned
// and how many candidates the force loop tests, never a bit of the trajectory. A dense shaken
// bed is chaotic within these steps, so one contact missed or one force sum reordered would
// show in the final state.
#include <gtest/gtest.h>

#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

std::string box(const std::string& neighbor) {
  return R"(
scene:
  kind: shaken_box
  count: 400
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.06}
  settle_time: 0.15
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 2.5e-5, steps: 1}
drive: {amplitude: 5.0e-4, frequency: 50}
seed: 5
)" + neighbor;
}

std::unique_ptr<Simulation> make(const std::string& neighbor) {
  return scenes::build_scene(config::parse_dem_config(box(neighbor), ".")).sim;
}

TEST(PruneMargin, AutomaticMarginGrowsWithTheStep) {
  EXPECT_DOUBLE_EQ(prune_margin_for(5e-6), 5e-5);
  EXPECT_DOUBLE_EQ(prune_margin_for(1e-5), 5e-5);  // the production dt: the margin measured before
  EXPECT_DOUBLE_EQ(prune_margin_for(2.5e-5), 1.25e-4);
}

TEST(PruneMargin, TheMarginChangesNoBit) {
  // Automatic (1.25e-4 m at this dt), the old fixed 5e-5 m, one near the skin and one so small
  // that the list is pruned almost every step.
  auto reference = make("");
  reference->run(1500);
  ASSERT_GT(reference->contact_count(), 0u);
  for (const char* margin : {"5.0e-5", "9.0e-4", "1.0e-6"}) {
    auto other = make(std::string("neighbor: {skin: 0.001, prune_margin: ") + margin + "}\n");
    other->run(1500);
    for (std::size_t i = 0; i < reference->particles().size(); ++i) {
      ASSERT_EQ(reference->particles().x[i], other->particles().x[i]) << margin << ", grain " << i;
      ASSERT_EQ(reference->particles().v[i], other->particles().v[i]) << margin << ", grain " << i;
      ASSERT_EQ(reference->particles().omega[i], other->particles().omega[i])
          << margin << ", grain " << i;
    }
    EXPECT_EQ(reference->ledger().work_pair, other->ledger().work_pair) << margin;
    EXPECT_EQ(reference->contact_count(), other->contact_count()) << margin;
  }
}

TEST(PruneMargin, AMarginBeyondTheSkinIsRefused) {
  try {
    config::parse_dem_config(box("neighbor: {skin: 0.001, prune_margin: 0.002}\n"), ".");
    FAIL() << "a prune margin beyond the skin was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("neighbor.prune_margin"), std::string::npos) << what;
    EXPECT_NE(what.find("at most neighbor.skin"), std::string::npos) << what;
  }
  EXPECT_THROW(config::parse_dem_config(box("neighbor: {prune_margin: -1.0e-5}\n"), "."),
               InputError);
  EXPECT_THROW(config::parse_dem_config(box("neighbor: {prune_margin: 0}\n"), "."), InputError);
}

}  // namespace
}  // namespace vibro
