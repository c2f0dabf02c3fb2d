// Placeholder registration; the two-block issue fills this in.
#include "apps/commands.hpp"

namespace vibro::apps {
void register_twoblock_command(CLI::App& root) {
  root.add_subcommand("twoblock", "Two-block and one-particle models (not yet built)");
}
}  // namespace vibro::apps
