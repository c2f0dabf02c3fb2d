#pragma once
// Test hook for the fuzzer (tests/fuzz/fuzz.py): with VIBRO_MAX_PARTICLE_STEPS=N in the
// environment, a DEM run or export whose scene would take more than N particle-steps (grains x
// steps, preparation included) is refused with exit 2 before any work. A fuzzed config that
// loses its short time keys falls back to the seed's 46 s run; that is a valid, long run, not a
// hang, and the budget tells the two apart. Unset (normal use), nothing is limited.
// VIBRO_MAX_TWOBLOCK_PERIODS=N does the same for `twoblock`: a job of more than N drive periods
// (cases x (transient_periods + measure_periods)) is refused, e.g. a sweep mutated to 2000
// frequencies (7 s of CPU, 47 s of wall time on the loaded 2-core VM: past the fuzzer's limit).
#include "config/dem_config.hpp"
#include "twoblock/twoblock_config.hpp"

namespace vibro::apps {
void check_work_budget(const config::DemConfig& c);
void check_work_budget(const twoblock::TwoBlockConfig& c);
}  // namespace vibro::apps
