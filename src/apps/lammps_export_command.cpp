// `vibro lammps-export CONFIG.yaml --dir DIR`: builds the scene exactly as `vibro dem` does
// (scenes::build_scene: for a rheometer, the config's packing or a fresh pour) and writes a LAMMPS
// data file + input reproducing it (convert/lammps_export.hpp).
#include <iostream>

#include "apps/commands.hpp"
#include "apps/work_budget.hpp"
#include "config/dem_config.hpp"
#include "convert/lammps_export.hpp"
#include "io/output_lock.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro::apps {

void register_lammps_export_command(CLI::App& root) {
  auto* sub = root.add_subcommand("lammps-export",
                                  "Write a LAMMPS data file + input reproducing a DEM scene");
  struct Options {
    std::string config, dir;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("config", o->config, "DEM config (YAML)")->required();
  sub->add_option("--dir", o->dir, "Directory to create (data.lmp, in.lmp, README.txt)")
      ->required();
  auto hooks = std::make_shared<TestHooks>();
  add_test_hooks(sub, *hooks, true, false, false);
  sub->callback([o, hooks]() {
    hooks->apply();
    // One writer per export folder (DIR.partial is removed and rebuilt): DIR.lock beside it.
    std::string dir = o->dir;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    const io::OutputLock lock(dir, "--dir");
    const config::DemConfig c = config::load_dem_config(o->config);
    // Refuse unexportable walls and bodies before a (possibly long) scene preparation.
    convert::check_scene_exportable(c);
    check_work_budget(c, hooks->max_particle_steps);
    auto sim = scenes::build_scene(c);
    const auto info = convert::write_lammps_export(c, *sim, o->dir);
    std::cerr << "vibro lammps-export: " << info.grains << " grains, " << info.vane_members
              << " vane members, " << info.lid_members << " lid members, " << info.steps
              << " steps -> " << o->dir << "\n";
  });
}

}  // namespace vibro::apps
