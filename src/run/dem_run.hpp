#pragma once
// Runs a configured DEM simulation to the end, sampling observables and writing the H5MD file.
#include <functional>
#include <map>
#include <string>

#include "config/dem_config.hpp"

namespace vibro::run {

struct DemRunOptions {
  std::string out_path;
  std::string final_state_csv;  // optional: the final state as a particles CSV
  int threads = 1;
  // With threads > 1: time one thread against `threads` now and then and step with the faster
  // (the results do not depend on the count); false keeps `threads` throughout.
  bool adaptive_threads = true;
  bool progress_to_terminal = false;  // live progress line on stderr
  // Where stderr is not a terminal (a job's log): a progress line every this many seconds of
  // wall time; 0: none. A minute: a long job's log says how far it is, a short one is unchanged.
  double progress_every_s = 60.0;
  // Every this many steps of the measuring run, a checkpoint `<out>.ckpt` (and the output so
  // far in `<out>.spool`); 0: none. A resumed run keeps the checkpoint's interval unless given.
  std::int64_t checkpoint_every = 0;
  // Continue from `<out>.ckpt` if it exists (InputError if it is corrupt or from another run).
  bool resume = false;
  // Test hook (`vibro dem --test-stop-after-step N`, a hidden option): the process kills itself
  // with SIGKILL right after step N of the measuring run (its outputs and checkpoint done), as
  // an external `kill -9` would. -1: never.
  std::int64_t stop_after_step = -1;
};

// Where a run writing `out_path` keeps its checkpoint and its spooled output.
std::string checkpoint_path_for(const std::string& out_path);
std::string spool_path_for(const std::string& out_path);

struct DemRunSummary {
  std::map<std::string, double> values;  // also written as /summary attributes
  // /summary's string attributes beside "scene" (an adaptive run's adaptive_stopped_by).
  std::map<std::string, std::string> strings;
};

// Throws InputError for bad input (before anything is written) and RuntimeFailure for runtime
// failures; either way no output file remains (a checkpointed run keeps its last checkpoint).
DemRunSummary run_dem(const config::DemConfig& config, const DemRunOptions& options);

}  // namespace vibro::run
