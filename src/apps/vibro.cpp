// vibro: one command line with subcommands (dem, twoblock, ...).
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/commands.hpp"
#include "core/errors.hpp"
#include "vibro/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vibro: vibrated granular matter, DEM and minimal models"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print the version and exit");
  vibro::apps::register_dem_command(app);
  vibro::apps::register_twoblock_command(app);
  vibro::apps::register_dump_command(app);
  vibro::apps::register_lammps_export_command(app);
  try {
    app.parse(argc, argv);
    if (show_version) {
      std::cout << "vibro " << vibro::kVersion << " (" << vibro::kGitDescribe << ")\n";
      return 0;
    }
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
      return 2;
    }
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const vibro::InputError& e) {
    std::cerr << "vibro: error: " << e.what() << "\n";
    return 2;
  } catch (const vibro::RuntimeFailure& e) {
    std::cerr << "vibro: runtime failure: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vibro: runtime failure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
