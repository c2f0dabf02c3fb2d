// Placeholder registration; the engine fills this in.
#include "apps/commands.hpp"

namespace vibro::apps {
void register_dem_command(CLI::App& root) {
  root.add_subcommand("dem", "Run a DEM simulation (not yet built)");
}
}  // namespace vibro::apps
