#pragma once
// Test hook for the fuzzer (tests/fuzz/fuzz.py): with VIBRO_MAX_PARTICLE_STEPS=N in the
// environment, a DEM run or export whose scene would take more than N particle-steps (grains x
// steps, preparation included) is refused with exit 2 before any work. A fuzzed config that
// loses its short time keys falls back to the seed's 46 s run; that is a valid, long run, not a
// hang, and the budget tells the two apart. Unset (normal use), nothing is limited.
#include "io/dem_config.hpp"

namespace vibro::apps {
void check_work_budget(const io::DemConfig& c);
}  // namespace vibro::apps
