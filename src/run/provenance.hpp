#pragma once
// The /provenance record of a run (which code, which build, which host, how long) and the
// process clocks a run reports its cost with.
#include <cstdint>
#include <ctime>
#include <string>

#include "io/h5md_writer.hpp"
#include "run/progress_line.hpp"

namespace vibro::run {

// Process CPU time (all threads) since `start` [s].
double cpu_seconds_since(std::clock_t start);
// Now, as 2026-12-22T01:02:03Z.
std::string utc_now();

// `resumed_from_step`: the step a resumed process started from, -1 for a fresh run.
io::Provenance run_provenance(int threads, Clock::time_point start, const std::string& start_utc,
                              std::int64_t resumed_from_step);

}  // namespace vibro::run
