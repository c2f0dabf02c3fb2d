#pragma once
// Whether a checkpoint continues the run a config describes.
#include <string>

#include "config/dem_config.hpp"
#include "run/run_state.hpp"

namespace vibro::run {

// InputError naming what differs between a checkpoint's run and this one, if anything does.
void require_same_run(const RunState& saved, const config::DemConfig& config,
                      const std::string& ckpt_path);

}  // namespace vibro::run
