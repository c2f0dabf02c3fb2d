#pragma once
// Runs a configured DEM simulation to the end, sampling observables and writing the H5MD file.
#include <functional>
#include <map>
#include <string>

#include "io/dem_config.hpp"

namespace vibro {

struct DemRunOptions {
  std::string out_path;
  std::string final_state_csv;  // optional: the final state as a particles CSV
  int threads = 1;
  bool progress_to_terminal = false;  // live progress line on stderr
};

struct DemRunSummary {
  std::map<std::string, double> values;  // also written as /summary attributes
};

// Throws InputError for bad input (before anything is written) and RuntimeFailure for runtime
// failures; either way no output file remains.
DemRunSummary run_dem(const io::DemConfig& config, const DemRunOptions& options);

}  // namespace vibro
