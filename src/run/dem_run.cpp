#include "run/dem_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/h5md_writer.hpp"
#include "io/output_spool.hpp"
#include "io/particles_csv.hpp"
#include "io/sha256.hpp"
#include "observe/adaptive_window.hpp"
#include "observe/output_units.hpp"
#include "observe/run_observables.hpp"
#include "run/input_digests.hpp"
#include "run/progress_line.hpp"
#include "run/provenance.hpp"
#include "run/resume_check.hpp"
#include "run/run_output.hpp"
#include "run/run_parameters.hpp"
#include "run/run_state.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/scene_builder.hpp"
#include "vibro/version.hpp"

namespace vibro::run {

namespace {

void remove_if_present(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

// A run that fails (a write error, an instability) before its first checkpoint leaves a spool
// nothing can resume from: remove it. With a checkpoint, both stay for --resume.
struct OrphanSpool {
  const std::string& spool;
  const std::string& ckpt;
  ~OrphanSpool() {
    std::error_code ec;
    if (!std::filesystem::exists(ckpt, ec)) std::filesystem::remove(spool, ec);
  }
};

// One run from config to file, in the order run() gives: the resume checked completely, the
// scene built (and restored), the output started, the loop, the summary and the file.
class DemRun {
 public:
  DemRun(const config::DemConfig& config, const DemRunOptions& options)
      : config_(config),
        options_(options),
        ckpt_path_(checkpoint_path_for(options.out_path)),
        spool_path_(spool_path_for(options.out_path)) {}

  DemRunSummary run();

 private:
  void check_options() const;
  void warn_packing_pressure() const;
  void read_resume();
  void build();
  void start_output();
  void write_static(io::H5mdWriter& w) const;
  void frame();
  void snapshot();
  void write_checkpoint();
  bool adaptive_stop(std::int64_t step);
  void loop();
  DemRunSummary summarize() const;
  void write_file(const DemRunSummary& summary);

  const config::DemConfig& config_;
  const DemRunOptions& options_;
  const std::string ckpt_path_, spool_path_;
  Clock::time_point start_ = Clock::now();
  // Process CPU time (all threads) beside the wall clock: the cost of a run when other jobs
  // share the cores (Snakemake's benchmark files sample it and miss up to 30 s of a job).
  std::clock_t start_cpu_ = std::clock();
  std::string start_utc_ = utc_now();

  std::vector<InputDigest> inputs_;  // read before the scene is built
  std::optional<io::CheckpointFile> restored_;
  std::optional<RunState> saved_;
  std::optional<io::OutputSpool> spool_;
  std::int64_t checkpoint_every_ = 0;
  scenes::Scene scene_;
  Simulation* sim_ = nullptr;  // scene_.sim
  double prepare_s_ = 0.0, prepare_cpu_s_ = 0.0;
  bool spooled_ = false;
  std::vector<std::int64_t> body_of_;
  std::vector<std::string> body_names_;
  std::optional<io::H5mdWriter> writer_;
  std::optional<RunOutput> output_;
  std::optional<observe::RunObservables> observables_;
  std::optional<observe::AdaptiveWindow> adaptive_;  // with time.adaptive
  std::int64_t first_step_ = 0;
  double loop_s_ = 0.0, loop_cpu_s_ = 0.0;
};

void DemRun::check_options() const {
  io::check_output_path_writable(options_.out_path);
  if (!options_.final_state_csv.empty()) io::check_output_path_writable(options_.final_state_csv);
  if (options_.checkpoint_every < 0) {
    throw InputError("--checkpoint-every is " + std::to_string(options_.checkpoint_every) +
                     ", expected a step count >= 1 (or 0 for none)");
  }
}

// A packing prepared under another lid pressure was compacted and settled for another load: the
// run is valid, but not the workflow's protocol (one packing per seed and pressure).
void DemRun::warn_packing_pressure() const {
  const auto it = scene_.packing_record.find("packing_prepared_pressure_pa");
  if (it == scene_.packing_record.end() || !std::isfinite(it->second)) return;
  const double p = config_.rheo.pressure_pa;
  if (std::abs(it->second - p) <= 1e-9 * std::max(std::abs(p), 1.0)) return;
  std::cerr << "vibro dem: warning: the packing '" << config_.rheo.packing_path
            << "' was prepared under a lid pressure of " << it->second
            << " Pa, this run's scene.pressure is " << p
            << " Pa: its bed was compacted and settled for another load (prepare a packing at "
               "this pressure for the workflow's protocol)\n";
}

// A resume is checked completely (checkpoint, run state, spool) before the scene is built.
void DemRun::read_resume() {
  inputs_ = input_digests(config_);
  if (options_.resume) {
    // lstat before anything opens them: a FIFO there would block the read, a link redirect it.
    io::check_own_file_if_present(ckpt_path_, "--resume: checkpoint");
    io::check_own_file_if_present(spool_path_, "--resume: output spool");
    if (std::filesystem::exists(ckpt_path_)) {
      restored_ = io::read_checkpoint_file(ckpt_path_);
      saved_ = decode_run_state(restored_->attachment, ckpt_path_);
      require_same_run(*saved_, config_, ckpt_path_);
      require_same_inputs(saved_->inputs, inputs_, ckpt_path_);
      if (restored_->config_fingerprint != io::fingerprint(config_.yaml_text)) {
        throw InputError("checkpoint '" + ckpt_path_ +
                         "' is corrupt: its fingerprint does not match its own config text");
      }
      if (saved_->git_describe != kGitDescribe) {
        std::cerr << "vibro dem: warning: checkpoint '" << ckpt_path_ << "' was written by vibro "
                  << saved_->git_describe << ", this is " << kGitDescribe
                  << "; the continuation is bitwise only if the physics code is unchanged\n";
      }
      spool_.emplace(
          io::OutputSpool::resume(spool_path_, saved_->spool_length, saved_->spool_hash));
    } else {
      std::cerr << "vibro dem: --resume: no checkpoint '" << ckpt_path_
                << "' exists; starting from scratch\n";
    }
  }
  checkpoint_every_ = options_.checkpoint_every > 0 ? options_.checkpoint_every
                                                    : (saved_ ? saved_->checkpoint_every : 0);
}

// The preparation (pour, settling, ...) is repeated on a resume: it is a deterministic function
// of the config (for any thread count), and the checkpoint then overwrites the state.
void DemRun::build() {
  const bool terminal = options_.progress_to_terminal;
  ProgressLine progress(ProgressLine::mode_for(terminal, options_.progress_every_s), 0, 0,
                        Clock::now(), options_.progress_every_s);
  scene_ = scenes::build_scene(
      config_, [&progress](const std::string& phase, double frac) { progress.phase(phase, frac); },
      options_.threads);
  if (terminal) std::cerr << "\r";
  sim_ = scene_.sim.get();
  warn_packing_pressure();
  sim_->set_adaptive_threads(options_.adaptive_threads);
  if (restored_) sim_->restore_checkpoint(restored_->state);
  prepare_s_ = std::chrono::duration<double>(Clock::now() - start_).count();
  prepare_cpu_s_ = cpu_seconds_since(start_cpu_);
}

// The file's fixed part; written first in both modes so the writer sees the same calls.
void DemRun::write_static(io::H5mdWriter& w) const {
  const ParticleState& p = sim_->particles();
  record_parameters(w, config_);
  w.set_observable_units(observe::observable_units());
  w.write_static_particle_data(p.radius, p.mass, body_of_, body_names_);
  if (!config_.snapshot_steps.empty()) {
    w.write_snapshot_static(p.radius, p.mass, body_of_, body_names_);
  }
}

// From here the run is valid input. A fresh run invalidates whatever an earlier run of this
// output left (an old file would look like this run's result if this one were killed).
void DemRun::start_output() {
  spooled_ = checkpoint_every_ > 0 || restored_.has_value();
  if (!restored_) {
    remove_if_present(ckpt_path_);
    remove_if_present(spool_path_);
    if (spooled_) {
      remove_if_present(options_.out_path);
      remove_if_present(io::digest_path_for(options_.out_path));
      spool_.emplace(io::OutputSpool::create(spool_path_));
    }
  }
  // Each particle's body (-1: a free grain) and the bodies' names: the trajectory puts the free
  // grains in /particles/grains and each body's members (vane, glued lid) in their own group.
  const std::size_t n = sim_->particles().size();
  body_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) body_of_[i] = sim_->body_of(i);
  for (const auto& b : sim_->bodies()) body_names_.push_back(b->name());
  if (!spooled_) {
    writer_.emplace(options_.out_path, "vibro", kGitDescribe);
    write_static(*writer_);
  }
  output_.emplace(writer_ ? &*writer_ : nullptr, spool_ ? &*spool_ : nullptr);
  observables_.emplace(config_, scene_);
  if (config_.adaptive.enabled) adaptive_.emplace(config_);
  if (saved_) {
    const observe::RunObservables::LidLoad lid_load{saved_->lid_force_sum_n,
                                                    saved_->lid_force_samples};
    observe::RunObservables::IntervalSums interval;
    if (saved_->interval_sums.size() != interval.sum.size()) {
      throw InputError("checkpoint '" + ckpt_path_ + "' is corrupt: it has " +
                       std::to_string(saved_->interval_sums.size()) + " interval sums, expected " +
                       std::to_string(interval.sum.size()));
    }
    std::copy(saved_->interval_sums.begin(), saved_->interval_sums.end(), interval.sum.begin());
    interval.steps = saved_->interval_steps;
    observables_->restore(saved_->averages, saved_->max_ledger_residual, ckpt_path_, lid_load,
                          interval);
  }
}

void DemRun::frame() {
  if (!config_.write_trajectory) return;
  const ParticleState& p = sim_->particles();
  output_->frame(sim_->step_count(), sim_->time(), p.x, p.v, p.omega);
}

// Every particle, bodies' members included, with the bodies' coordinates.
void DemRun::snapshot() {
  const ParticleState& p = sim_->particles();
  output_->snapshot(sim_->step_count(), sim_->time(), p.x, p.v, p.omega,
                    observables_->snapshot_scalars());
}

void DemRun::write_checkpoint() {
  spool_->flush();  // the checkpoint then covers exactly the records written so far
  RunState r;
  r.yaml_text = config_.yaml_text;
  r.parameters = flat_parameters(config_);
  r.threads = options_.threads;
  r.checkpoint_every = checkpoint_every_;
  r.spool_length = spool_->length();
  r.spool_hash = spool_->hash();
  r.max_ledger_residual = observables_->max_ledger_residual();
  r.averages = observables_->accumulator_samples();
  const observe::RunObservables::LidLoad lid_load = observables_->lid_load();
  r.lid_force_sum_n = lid_load.force_sum_n;
  r.lid_force_samples = lid_load.samples;
  const observe::RunObservables::IntervalSums& interval = observables_->interval_sums();
  r.interval_sums.assign(interval.sum.begin(), interval.sum.end());
  r.interval_steps = interval.steps;
  r.git_describe = kGitDescribe;
  r.inputs = inputs_;
  io::write_checkpoint(ckpt_path_, sim_->save_checkpoint(), io::fingerprint(config_.yaml_text),
                       encode_run_state(r));
}

// The adaptive window's check, if `step` is a check step; true: the run stops there.
bool DemRun::adaptive_stop(std::int64_t step) {
  if (!adaptive_ || !adaptive_->due(step) || !adaptive_->check(step, *observables_)) return false;
  // The progress line ends with its own newline only at the cap's step.
  if (options_.progress_to_terminal && step != config_.steps) std::cerr << "\n";
  std::cerr << "vibro dem: " << adaptive_->stop_line() << "\n";
  return true;
}

void DemRun::loop() {
  first_step_ = sim_->step_count();
  if (!restored_) {
    observables_->sample(*output_);
    frame();
  }
  // A run resumed from the checkpoint of its stopping step (killed while its file was written)
  // stops again at once: the check sees the series it saw then.
  bool stop = restored_ && adaptive_stop(first_step_);
  const std::vector<std::int64_t>& snaps = config_.snapshot_steps;
  std::size_t next_snapshot = static_cast<std::size_t>(
      std::upper_bound(snaps.begin(), snaps.end(), first_step_) - snaps.begin());
  const auto loop_start = Clock::now();
  ProgressLine progress(
      ProgressLine::mode_for(options_.progress_to_terminal, options_.progress_every_s), first_step_,
      config_.steps, loop_start, options_.progress_every_s);
  const std::clock_t loop_start_cpu = std::clock();
  for (std::int64_t k = first_step_ + 1; !stop && k <= config_.steps; ++k) {
    sim_->step();
    observables_->accumulate_step();
    if (k % config_.observe_every == 0) observables_->sample(*output_);
    if (k % config_.output_every == 0) frame();
    if (next_snapshot < snaps.size() && snaps[next_snapshot] == k) {
      snapshot();
      ++next_snapshot;
    }
    stop = adaptive_stop(k);
    // The last step's checkpoint lets a run killed while the file is assembled finish at once.
    if (checkpoint_every_ > 0 && (k % checkpoint_every_ == 0 || k == config_.steps || stop)) {
      write_checkpoint();
    }
    if ((k & 255) == 0 || k == config_.steps) progress.update(k, sim_->time());
    if (k == options_.stop_after_step) std::raise(SIGKILL);
  }
  loop_s_ = std::chrono::duration<double>(Clock::now() - loop_start).count();
  loop_cpu_s_ = cpu_seconds_since(loop_start_cpu);
  // The window's averages over [t0, t_stop]; the checkpoints above kept every sample.
  if (adaptive_) observables_->start_window_at(adaptive_->window_start());
}

DemRunSummary DemRun::summarize() const {
  DemRunSummary summary;
  auto& v = summary.values;
  const double n = observables_->grain_count();
  // The last step: config_.steps, or an adaptive run's stopping step.
  const std::int64_t last_step = sim_->step_count();
  const double steps_here = static_cast<double>(last_step - first_step_);
  v["steps"] = static_cast<double>(last_step);
  v["time_s"] = sim_->time();
  v["particles"] = n;
  v["neighbor_builds"] = static_cast<double>(sim_->neighbor_builds());
  // Wall-clock values of this process (a resumed run: of its part only).
  v["loop_wall_time_s"] = loop_s_;
  v["prepare_wall_time_s"] = prepare_s_;  // scene building: pouring and settling included
  v["loop_cpu_time_s"] = loop_cpu_s_;     // process CPU time, all threads
  v["prepare_cpu_time_s"] = prepare_cpu_s_;
  v["particle_steps_per_s"] = loop_s_ > 0 ? n * steps_here / loop_s_ : 0.0;
  // With several threads requested, how many steps they stepped (the rest one thread, which
  // the engine's timing found faster, or the preparation's own steps).
  v["multithreaded_steps"] = static_cast<double>(sim_->multithreaded_steps());
  observables_->add_summary(v);
  if (adaptive_) adaptive_->add_summary(v, summary.strings);
  // The packing's density and preparation, recorded before a resume overwrote the state.
  for (const auto& [key, value] : scene_.packing_record) v[key] = value;
  // A value without enough samples (a standard error from fewer than 4, a mean of none) is
  // absent from /summary rather than NaN: readers treat a missing key as "not measured".
  std::erase_if(v, [](const auto& kv) { return !std::isfinite(kv.second); });
  return summary;
}

void DemRun::write_file(const DemRunSummary& summary) {
  if (spooled_) {
    // The H5MD file from the spool: the same writer calls, in the same order, as a direct run.
    spool_->close();
    writer_.emplace(options_.out_path, "vibro", kGitDescribe);
    write_static(*writer_);
    io::replay_spool(spool_path_, *writer_);
  }
  std::map<std::string, std::string> summary_units;
  for (const auto& [key, value] : summary.values) {
    if (const std::string unit = observe::summary_unit(key); !unit.empty()) {
      summary_units[key] = unit;
    }
  }
  std::map<std::string, std::string> strings = summary.strings;
  strings["scene"] = config::scene_kind_name(config_.kind);
  writer_->write_summary(summary.values, strings, summary_units);
  io::Provenance provenance =
      run_provenance(options_.threads, start_, start_utc_, restored_ ? first_step_ : -1);
  for (const InputDigest& d : inputs_) provenance.input_digests[d.attribute] = d.sha256;
  writer_->write_provenance(provenance);
  // Both outputs or neither: the CSV is written completely (its write errors seen) before the
  // HDF5 file is committed, and renamed into place only after it.
  std::optional<io::AtomicOutputFile> final_state;
  if (!options_.final_state_csv.empty()) {
    final_state.emplace(io::stage_particles_csv(options_.final_state_csv, sim_->particles()));
  }
  // The digest beside the file (io/sha256.hpp): the old one goes first, so that a run killed
  // between the rename and the new digest leaves a file without a digest, never a wrong one.
  remove_if_present(io::digest_path_for(options_.out_path));
  writer_->finalize();
  try {
    io::write_digest_file(options_.out_path);
    if (final_state) final_state->commit();
  } catch (...) {
    remove_if_present(options_.out_path);
    remove_if_present(io::digest_path_for(options_.out_path));
    throw;
  }
  if (spooled_) {
    // Only now, with the file in place: a run killed before this point resumes from them.
    remove_if_present(ckpt_path_);
    remove_if_present(spool_path_);
  }
}

DemRunSummary DemRun::run() {
  check_options();
  read_resume();
  build();
  OrphanSpool orphan_spool{spool_path_, ckpt_path_};
  start_output();
  loop();
  const DemRunSummary summary = summarize();
  write_file(summary);
  return summary;
}

}  // namespace

std::string checkpoint_path_for(const std::string& out_path) { return out_path + ".ckpt"; }
std::string spool_path_for(const std::string& out_path) { return out_path + ".spool"; }

DemRunSummary run_dem(const config::DemConfig& config, const DemRunOptions& options) {
  return DemRun(config, options).run();
}

}  // namespace vibro::run
