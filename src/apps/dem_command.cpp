// `vibro dem CONFIG.yaml --out RUN.h5 [--threads N] [--checkpoint-every N] [--resume]
// [--progress-every S]`: one DEM run.
#include <unistd.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "apps/commands.hpp"
#include "apps/output_claim.hpp"
#include "apps/work_budget.hpp"
#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/sha256.hpp"
#include "run/dem_run.hpp"
#include "scenes/rheometer_packing.hpp"

namespace vibro::apps {

namespace {
// Every file the run writes, with the names it writes them under first, and every file it
// reads: checked apart and locked before the run starts (apps/output_claim.hpp).
std::vector<io::OutputLock> claim_dem_outputs(const config::DemConfig& config,
                                              const std::string& config_path,
                                              const run::DemRunOptions& options) {
  const std::string ckpt = run::checkpoint_path_for(options.out_path);
  const std::string save = config.rheo.save_packing_path;
  std::vector<io::NamedFile> outputs = {
      {options.out_path,
       "--out",
       {ckpt, io::partial_path_for(ckpt), run::spool_path_for(options.out_path),
        io::digest_path_for(options.out_path),
        io::partial_path_for(io::digest_path_for(options.out_path))}},
      {options.final_state_csv, "--final-state"}};
  if (!save.empty()) {
    const std::string side = scenes::packing_sidecar_path(save);
    outputs.push_back({save, "scene.save_packing", {side, io::partial_path_for(side)}});
  }
  std::vector<io::NamedFile> inputs = {
      {config_path, "config file"},
      {config.particles_path, "particles file (scene.particles_file)"}};
  if (!config.rheo.packing_path.empty()) {
    inputs.push_back({config.rheo.packing_path, "packing (scene.packing)"});
    inputs.push_back({scenes::packing_sidecar_path(config.rheo.packing_path), "packing sidecar"});
  }
  return claim_outputs(outputs, inputs);
}
}  // namespace

void register_dem_command(CLI::App& root) {
  auto* sub = root.add_subcommand("dem", "Run a DEM simulation and write an H5MD file");
  auto config_path = std::make_shared<std::string>();
  auto options = std::make_shared<run::DemRunOptions>();
  sub->add_option("config", *config_path, "YAML configuration (SI units)")->required();
  sub->add_option("--out", options->out_path, "Output HDF5 (H5MD) file")->required();
  sub->add_option("--final-state", options->final_state_csv,
                  "Also write the final state as a particles CSV (a packing for later runs)");
  sub->add_option(
         "--threads", options->threads,
         "Threads of the step loop (scene preparation included); any count gives the same bits")
      ->check(CLI::Range(1, 1024));
  sub->add_flag(
      "--fixed-threads", [options](std::int64_t) { options->adaptive_threads = false; },
      "Step with --threads throughout (by default the engine times N against one "
      "thread now and then and keeps N only when 5 % faster; results are the same bits)");
  sub->add_option("--checkpoint-every", options->checkpoint_every,
                  "Write a checkpoint (RUN.h5.ckpt, with the output so far in RUN.h5.spool) "
                  "every N steps of the measuring run")
      ->check(CLI::Range(std::int64_t{1}, std::numeric_limits<std::int64_t>::max()));
  sub->add_option("--progress-every", options->progress_every_s,
                  "Where stderr is not a terminal (a job's log): a progress line (step, "
                  "simulated time, steps/s, time left) every SECONDS of wall time (0: none); on "
                  "a terminal the live line is drawn instead")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sub->add_flag("--resume", options->resume,
                "Continue from RUN.h5.ckpt if it exists (else start from scratch); refused if "
                "it is corrupt or was written for another config");
  auto hooks = std::make_shared<TestHooks>();
  add_test_hooks(sub, *hooks, true, false, true);
  sub->callback([config_path, options, hooks]() {
    hooks->apply();
    options->stop_after_step = hooks->stop_after_step;
    // Before anything is read or built: no output may overwrite an input or another output.
    io::check_output_is_not_input(options->out_path, "--out", *config_path, "config file");
    io::check_output_is_not_input(options->final_state_csv, "--final-state", *config_path,
                                  "config file");
    io::check_output_is_not_input(options->final_state_csv, "--final-state", options->out_path,
                                  "--out file");
    io::check_output_is_not_input(options->out_path, "--out", options->final_state_csv,
                                  "--final-state file");
    const config::DemConfig config = config::load_dem_config(*config_path);
    const std::vector<io::OutputLock> locks = claim_dem_outputs(config, *config_path, *options);
    check_work_budget(config, hooks->max_particle_steps);
    options->progress_to_terminal = isatty(STDERR_FILENO) != 0;
    const run::DemRunSummary s = run::run_dem(config, *options);
    const auto& v = s.values;
    // A value the run could not measure (too few samples) is absent from the summary: say so
    // instead of printing "nan".
    auto get = [&v](const char* k) {
      const auto it = v.find(k);
      std::ostringstream text;
      text << std::setprecision(static_cast<int>(std::cerr.precision()));
      if (it == v.end()) {
        text << "n/a";
      } else {
        text << it->second;
      }
      return text.str();
    };
    std::cerr << std::setprecision(6) << "vibro dem: " << config::scene_kind_name(config.kind)
              << ", " << get("particles") << " grains, " << get("steps")
              << " steps to t = " << get("time_s") << " s in " << get("loop_wall_time_s") << " s ("
              << get("particle_steps_per_s") << " particle-steps/s)"
              << (options->threads > 1 ? "; " + get("multithreaded_steps") + " steps with " +
                                             std::to_string(options->threads) + " threads"
                                       : std::string())
              << "; K = " << get("K") << " J; mean contacts " << get("contacts_mean") << "; wrote "
              << options->out_path << "\n";
    if (config.kind == config::SceneKind::kRheometer) {
      // Only what this run measured: a run without vane has no <Omega> and eta, one with the
      // plate lid or without a lid no lid height; a value without enough samples is "n/a".
      auto has = [&v](const char* k) { return v.count(k) > 0; };
      auto load_fraction = [&v]() -> std::string {
        const auto f = v.find("lid_contact_force_mean"), w = v.find("lid_weight");
        if (f == v.end() || w == v.end() || !(w->second != 0.0)) return "n/a";
        std::ostringstream text;
        text << std::setprecision(4) << f->second / w->second;
        return text.str();
      };
      std::cerr << std::setprecision(4);
      std::ostringstream line;
      line << std::setprecision(4);
      if (config.adaptive.enabled) {
        line << "vibro dem: rheometer over the adaptive window [t0, t_stop] = ["
             << get("adaptive_t0_s") << ", " << get("adaptive_stop_time_s") << "] s:";
      } else {
        line << "vibro dem: rheometer over [t0, t0 + T] = [" << config.rheo.transient_s << ", "
             << config.rheo.transient_s + config.rheo.measure_s << "] s:";
      }
      if (has("mean_omega_deg_s")) {
        line << " <Omega> = " << get("mean_omega_deg_s") << " +- " << get("mean_omega_stderr_deg_s")
             << " deg/s, eta = " << get("eta") << " +- " << get("eta_stderr") << " N m s/deg,";
      }
      line << " K = " << get("K") << " +- " << get("K_stderr") << " J (container frame "
           << get("K_container") << " J), Kbar = " << get("Kbar");
      if (has("lid_z_mean")) {
        line << ", lid z = " << get("lid_z_mean") << " m, grains carry " << load_fraction()
             << " of the lid's weight";
      }
      line << "; scene prepared in " << get("prepare_wall_time_s") << " s\n";
      std::cerr << line.str();
    }
  });
}

}  // namespace vibro::apps
