// Shared by the rheometer tests: a scene run straight through, and the same scene run part
// way, checkpointed, rebuilt from its config and restored, then run to the same step. The
// callers compare the two for bitwise equality.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "config/dem_config.hpp"
#include "engine/simulation.hpp"
#include "scenes/scene_builder.hpp"
#include "state/checkpoint_state.hpp"

namespace vibro {

struct StraightAndResumed {
  std::unique_ptr<Simulation> straight;
  std::unique_ptr<Simulation> resumed;
};

// `before` steps, a checkpoint, a fresh scene restored from it, `after` more steps; the
// straight run takes before + after steps.
inline StraightAndResumed run_straight_and_resumed(const config::DemConfig& cfg,
                                                   std::int64_t before, std::int64_t after) {
  StraightAndResumed out;
  out.straight = scenes::build_scene(cfg).sim;
  out.straight->run(before + after);
  auto first = scenes::build_scene(cfg);
  first->run(before);
  const CheckpointState state = first->save_checkpoint();
  first.sim.reset();
  out.resumed = scenes::build_scene(cfg).sim;
  out.resumed->restore_checkpoint(state);
  out.resumed->run(after);
  return out;
}

// Every particle's position and velocity equal, bit for bit.
inline void expect_same_particles(const Simulation& a_sim, const Simulation& b_sim) {
  const auto& a = a_sim.particles();
  const auto& b = b_sim.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << "particle " << i;
    ASSERT_EQ(a.v[i], b.v[i]) << "particle " << i;
  }
}

}  // namespace vibro
