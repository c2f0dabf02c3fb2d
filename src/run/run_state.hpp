#pragma once
// What a DEM run adds to the engine's checkpoint (the attachment of io/checkpoint_file): how to
// check that a resume continues the same run, where its output stands, and the accumulators of
// /summary. Encoded as a versioned byte string; decoding refuses anything malformed.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "run/input_digests.hpp"

namespace vibro::run {

// 2: the inputs' digests (run/input_digests.hpp) follow git_describe.
// 3: the lid's load over the transient so far (observe::RunObservables::LidLoad) follows them,
//    so that a resumed run checks the lid over the whole transient (issue 24). A version 2
//    checkpoint is still read: its run resumes, with that check on the resumed part only.
// 4: the sums of the current observing interval (observe::RunObservables::IntervalSums) follow:
//    the averages are of interval means since then, so an older checkpoint's averages (of single
//    samples) and its spool (without the NAME_interval_mean series) cannot be continued, and
//    versions 2 and 3 are refused.
constexpr std::uint32_t kRunStateVersion = 4;
constexpr std::uint32_t kOldestRunStateVersion = 4;

// What the DEM run adds to the engine's checkpoint: how to check that a resume continues the
// same run, where its output stands, and the accumulators of /summary.
struct RunState {
  std::string yaml_text;
  std::map<std::string, std::string> parameters;  // run/run_parameters.hpp: flat_parameters()
  int threads = 1;  // of the process that wrote it (a resume may use another count)
  std::int64_t checkpoint_every = 0;
  std::uint64_t spool_length = 0, spool_hash = 0;
  double max_ledger_residual = 0.0;
  std::vector<std::vector<double>>
      averages;  // samples of each observe::TimeAverage, in a fixed order
  std::string git_describe;
  std::vector<InputDigest> inputs;  // the inputs' SHA-256 when the run started
  // Since version 3: the lid's contact force summed over the transient's observations so far,
  // and their count.
  double lid_force_sum_n = 0.0;
  std::uint64_t lid_force_samples = 0;
  // Version 4: the averaged quantities summed over the steps since the last sample, and their
  // count.
  std::vector<double> interval_sums;
  std::int64_t interval_steps = 0;
};

std::vector<unsigned char> encode_run_state(const RunState& r);
// Writes version kRunStateVersion.
// InputError naming `path` (the checkpoint) if `data` is not a run state of a version from
// kOldestRunStateVersion to kRunStateVersion (another version is named as such).
RunState decode_run_state(const std::vector<unsigned char>& data, const std::string& path);

}  // namespace vibro::run
