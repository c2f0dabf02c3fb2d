// `vibro dem CONFIG.yaml --out RUN.h5 [--threads N] [--checkpoint-every N] [--resume]`: one
// DEM run.
#include <unistd.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <limits>

#include "apps/commands.hpp"
#include "core/errors.hpp"
#include "io/dem_config.hpp"
#include "observe/dem_run.hpp"

namespace vibro::apps {

void register_dem_command(CLI::App& root) {
  auto* sub = root.add_subcommand("dem", "Run a DEM simulation and write an H5MD file");
  auto config_path = std::make_shared<std::string>();
  auto options = std::make_shared<DemRunOptions>();
  sub->add_option("config", *config_path, "YAML configuration (SI units)")->required();
  sub->add_option("--out", options->out_path, "Output HDF5 (H5MD) file")->required();
  sub->add_option("--final-state", options->final_state_csv,
                  "Also write the final state as a particles CSV (a packing for later runs)");
  sub->add_option("--threads", options->threads,
                  "OpenMP threads of the step loop (scene preparation included)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("--fixed-threads", [options](std::int64_t) { options->adaptive_threads = false; },
                "Step with --threads throughout (by default the engine times one thread "
                "against N now and then and uses the faster; results are the same bits)");
  sub->add_option("--checkpoint-every", options->checkpoint_every,
                  "Write a checkpoint (RUN.h5.ckpt, with the output so far in RUN.h5.spool) "
                  "every N steps of the measuring run")
      ->check(CLI::Range(std::int64_t{1}, std::numeric_limits<std::int64_t>::max()));
  sub->add_flag("--resume", options->resume,
                "Continue from RUN.h5.ckpt if it exists (else start from scratch); refused if "
                "it is corrupt or was written for another config");
  sub->callback([config_path, options]() {
    const io::DemConfig config = io::load_dem_config(*config_path);
    options->progress_to_terminal = isatty(STDERR_FILENO) != 0;
    const DemRunSummary s = run_dem(config, *options);
    const auto& v = s.values;
    std::cerr << std::setprecision(6) << "vibro dem: " << config.kind << ", "
              << v.at("particles") << " grains, " << v.at("steps") << " steps to t = "
              << v.at("time_s") << " s in " << v.at("loop_wall_time_s") << " s ("
              << v.at("particle_steps_per_s") << " particle-steps/s); K = " << v.at("K")
              << " J; mean contacts " << v.at("contacts_mean") << "; wrote "
              << options->out_path << "\n";
    if (config.kind == "rheometer") {
      // Only what this run measured: a run without vane has no <Omega> and eta, one with the
      // plate lid or without a lid no lid height.
      auto has = [&v](const char* k) { return v.count(k) > 0; };
      std::ostringstream line;
      line << std::setprecision(4) << "vibro dem: rheometer over [t0, t0 + T] = ["
           << config.rheo.transient_s << ", "
           << config.rheo.transient_s + config.rheo.measure_s << "] s:";
      if (has("mean_omega_deg_s")) {
        line << " <Omega> = " << v.at("mean_omega_deg_s") << " +- "
             << v.at("mean_omega_stderr_deg_s") << " deg/s, eta = " << v.at("eta") << " +- "
             << v.at("eta_stderr") << " N m s/deg,";
      }
      line << " K = " << v.at("K") << " +- " << v.at("K_stderr") << " J (container frame "
           << v.at("K_container") << " J), Kbar = " << v.at("Kbar");
      if (has("lid_z_mean")) {
        line << ", lid z = " << v.at("lid_z_mean") << " m, grains carry "
             << v.at("lid_contact_force_mean") / v.at("lid_weight") << " of the lid's weight";
      }
      line << "; scene prepared in " << v.at("prepare_wall_time_s") << " s\n";
      std::cerr << line.str();
    }
  });
}

}  // namespace vibro::apps
