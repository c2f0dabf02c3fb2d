#pragma once
// Each subcommand registers itself on the root CLI11 app. The callbacks throw vibro::InputError
// for bad input (exit 2) and vibro::RuntimeFailure for runtime failures (exit 1).
#include <CLI/CLI.hpp>

namespace vibro::apps {
void register_dem_command(CLI::App& root);
void register_twoblock_command(CLI::App& root);
void register_dump_command(CLI::App& root);
void register_lammps_export_command(CLI::App& root);
}  // namespace vibro::apps
