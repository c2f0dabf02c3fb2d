#pragma once
// scene.kind: shaken_box — grains inserted at random non-overlapping positions in a vertical
// cylinder (from the seed), settled under gravity with the walls at rest, then the clock
// restarted for the shaking run.
#include <memory>

#include "config/dem_config.hpp"
#include "engine/simulation.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro::scenes {

// Places scene.count grains in the insertion region; InputError if they do not fit.
void insert_random(const config::DemConfig& c, ParticleState& p);

// `s` holds the walls, material and drive of the config (common_setup); the grains are added.
std::unique_ptr<Simulation> build_shaken_box(const config::DemConfig& c, SimulationSetup s,
                                             const PrepareProgress& progress, int threads);

}  // namespace vibro::scenes
