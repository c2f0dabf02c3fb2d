#pragma once
// Test hooks for the fuzzer (tests/fuzz/fuzz.py), hidden options of the commands:
// `--test-max-particle-steps N` refuses (exit 2, before any work) a DEM run or export whose scene
// would take more than N particle-steps (grains x steps, preparation included). A fuzzed config
// that loses its short time keys falls back to the seed's 46 s run; that is a valid, long run,
// not a hang, and the budget tells the two apart. `--test-max-twoblock-periods N` does the same
// for `twoblock`: a job of more than N drive periods (cases x (transient_periods +
// measure_periods)) is refused, e.g. a sweep mutated to 2000 frequencies. Without them (normal
// use; a negative budget) nothing is limited.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "config/dem_config.hpp"
#include "twoblock/twoblock_config.hpp"

namespace vibro::apps {

void check_work_budget(const config::DemConfig& c, double budget);
void check_work_budget(const twoblock::TwoBlockConfig& c, double budget);

// The hidden test options of one subcommand; apply() at the start of its callback.
struct TestHooks {
  std::string fail_rename;
  double max_particle_steps = -1.0;
  double max_twoblock_periods = -1.0;
  std::int64_t stop_after_step = -1;
  void apply() const;
};
// Registers --test-fail-rename and the given budget options (hidden from --help).
void add_test_hooks(CLI::App* sub, TestHooks& hooks, bool particle_steps, bool twoblock_periods,
                    bool stop_after_step);

}  // namespace vibro::apps
