#include "run/dem_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <ctime>
#include <numbers>
#include <type_traits>
#include <vector>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/h5md_writer.hpp"
#include "io/output_spool.hpp"
#include "io/particles_csv.hpp"
#include "observe/output_units.hpp"
#include "observe/run_sanity.hpp"
#include "observe/time_average.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/scene_builder.hpp"
#include "vibro/version.hpp"

namespace vibro::run {

namespace {

using Clock = std::chrono::steady_clock;

double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The resolved configuration as /parameters writes it (also what a checkpoint compares).
struct ResolvedParameters {
  std::map<std::string, std::string> s;
  std::map<std::string, double> d;
  std::map<std::string, std::int64_t> i;
};

ResolvedParameters resolved_parameters(const config::DemConfig& c) {
  std::map<std::string, std::string> s{{"scene.kind", c.kind},
                                       {"drive.velocity", c.drive.velocity ==
                                                                  WallVelocity::kAnalytic
                                                              ? "analytic"
                                                              : "backward_difference"},
                                       {"units", "SI"}};
  std::map<std::string, double> d{{"material.kn", c.material.kn},
                                  {"material.kt", c.material.kt},
                                  {"material.gamma_n", c.material.gamma_n},
                                  {"material.gamma_t", c.material.gamma_t},
                                  {"material.mu", c.material.mu},
                                  {"time.dt", c.dt_s},
                                  {"drive.amplitude", c.drive.amplitude_m},
                                  {"drive.frequency", c.drive.frequency_hz},
                                  {"drive.phase", c.drive.phase_rad},
                                  {"drive.offset", c.drive.offset_m},
                                  {"gravity.x", c.gravity.x()},
                                  {"gravity.y", c.gravity.y()},
                                  {"gravity.z", c.gravity.z()},
                                  {"neighbor.skin", c.skin_m},
                                  {"stability.max_overlap_ratio", c.max_overlap_ratio}};
  std::map<std::string, std::int64_t> i{{"time.steps", c.steps},
                                        {"output.every", c.output_every},
                                        {"output.observe_every", c.observe_every},
                                        {"seed", static_cast<std::int64_t>(c.seed)},
                                        {"material.tangential_damping",
                                         c.material.tangential_damping ? 1 : 0},
                                        {"walls", static_cast<std::int64_t>(c.walls.size())}};
  if (c.kind == "shaken_box") {
    d["scene.radius"] = c.box.radius_m;
    d["scene.density"] = c.box.density_kg_m3;
    d["scene.settle_time"] = c.box.settle_time_s;
    i["scene.count"] = c.box.count;
  }
  if (c.kind == "rheometer") {
    // Every assumed dimension of the apparatus is recorded with the value used.
    const config::RheometerSpec& r = c.rheo;
    s["scene.lid.model"] = r.lid_model;
    s["scene.packing"] = r.packing_path;
    d["scene.amplitude"] = r.amplitude_m;
    d["scene.frequency"] = r.frequency_hz;
    d["scene.pressure"] = r.pressure_pa;
    d["scene.torque"] = r.torque_n_m;
    d["scene.radius"] = r.radius_m;
    d["scene.density"] = r.density_kg_m3;
    d["scene.container.disk_radius"] = r.disk_radius_m;
    d["scene.container.cone_height"] = r.cone_height_m;
    d["scene.container.radius"] = r.container_radius_m;
    d["scene.container.height"] = r.container_height_m;
    d["scene.blade.radius"] = r.vane_radius_m;
    d["scene.blade.spacing"] = r.vane_spacing_m;
    d["scene.blade.center_z"] = r.vane_center_z_m;
    d["scene.blade.density"] = r.vane_density_kg_m3;
    d["scene.lid.radius"] = r.lid_radius_m;
    d["scene.lid.gap"] = r.lid_gap_m;
    d["scene.lid.mass"] = scenes::rheometer_lid_mass(r, c.gravity);
    d["scene.prepare.settle_time"] = r.settle_time_s;
    d["scene.prepare.pour_shake.amplitude"] = r.pour_shake_amplitude_m;
    d["scene.prepare.pour_shake.frequency"] = r.pour_shake_frequency_hz;
    d["scene.prepare.pour_shake.duration"] = r.pour_shake_duration_s;
    d["scene.prepare.pour_shake.taper"] = r.pour_shake_taper_s;
    d["scene.prepare.compact.amplitude"] = r.compact_amplitude_m;
    d["scene.prepare.compact.frequency"] = r.compact_frequency_hz;
    d["scene.prepare.compact.time"] = r.compact_time_s;
    d["scene.prepare.rest_time"] = r.rest_time_s;
    d["scene.prepare.lid_settle_time"] = r.lid_settle_time_s;
    d["time.transient"] = r.transient_s;
    d["time.measure"] = r.measure_s;
    i["scene.count"] = r.count;
    i["scene.vane"] = r.vane ? 1 : 0;
    i["scene.blade.long"] = r.vane_long;
    i["scene.blade.high"] = r.vane_high;
    i["scene.lid.count_target"] = r.lid_count;
    // The lattice actually used (the count closest to the target, see bodies/vertical_slider).
    const LidLattice lattice =
        VerticalSlider::square_lattice(r.container_radius_m - r.lid_radius_m, r.lid_count);
    d["scene.lid.spacing"] = lattice.spacing_m;
    i["scene.lid.members"] = static_cast<std::int64_t>(lattice.offsets_m.size());
    i["scene.lid.centred"] = lattice.centred ? 1 : 0;
  }
  return {s, d, i};
}

void record_parameters(io::H5mdWriter& w, const config::DemConfig& c) {
  const ResolvedParameters r = resolved_parameters(c);
  std::map<std::string, std::string> units;
  for (const auto& [key, value] : r.d) units[key] = observe::parameter_unit(key);
  for (const auto& [key, value] : r.i) units[key] = observe::parameter_unit(key);
  std::erase_if(units, [](const auto& entry) { return entry.second.empty(); });
  w.write_parameters(c.yaml_text, r.s, r.d, r.i, units);
}

// One flat key -> text map of everything that decides a run's output, for telling a user how
// a checkpoint's configuration differs from theirs.
std::map<std::string, std::string> flat_parameters(const config::DemConfig& c) {
  const ResolvedParameters r = resolved_parameters(c);
  std::map<std::string, std::string> flat = r.s;
  // Shortest round-trip text: equal text means equal bits, and it reads as given (2.5e-4).
  auto exact = [](double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
  };
  for (const auto& [k, v] : r.d) flat[k] = exact(v);
  for (const auto& [k, v] : r.i) flat[k] = std::to_string(v);
  std::string snaps;
  for (double t : c.snapshot_times_s) snaps += (snaps.empty() ? "" : " ") + exact(t);
  flat["output.snapshots"] = "[" + snaps + "]";
  flat["output.energy"] = c.track_energy ? "true" : "false";
  flat["output.trajectory"] = c.write_trajectory ? "true" : "false";
  return flat;
}

class ProgressLine {
 public:
  ProgressLine(bool enabled, std::int64_t total) : enabled_(enabled), total_(total) {}
  void update(std::int64_t step, double t_s, Clock::time_point start) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(500) && step != total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
    std::cerr << "\rstep " << step << "/" << total_ << "  t = " << std::setprecision(4) << t_s
              << " s  " << std::setprecision(3) << rate << " steps/s  ETA "
              << std::setprecision(3) << eta << " s   " << std::flush;
    if (step == total_) std::cerr << "\n";
  }

 private:
  bool enabled_;
  std::int64_t total_;
  Clock::time_point last_{};
};

// --- Checkpointed runs ------------------------------------------------------------------------

// Bytes of the run's own state, carried in the checkpoint file's attachment.
class Bytes {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    data.insert(data.end(), b, b + sizeof(T));
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
  }
  void doubles(const std::vector<double>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (double x : v) pod(x);
  }
  std::vector<unsigned char> data;
};

class BytesReader {
 public:
  BytesReader(const std::vector<unsigned char>& d, std::string path) : d_(d), path_(std::move(path)) {}
  template <class T>
  T pod() {
    if (pos_ + sizeof(T) > d_.size()) fail();
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    if (n > d_.size() - pos_) fail();
    std::string s(d_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  d_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return s;
  }
  std::vector<double> doubles() {
    const auto n = pod<std::uint64_t>();
    if (n > (d_.size() - pos_) / sizeof(double)) fail();
    std::vector<double> v(n);
    for (auto& x : v) x = pod<double>();
    return v;
  }
  bool done() const { return pos_ == d_.size(); }
  [[noreturn]] void fail() const {
    throw InputError("checkpoint '" + path_ + "' is corrupt: its run state is malformed");
  }

 private:
  const std::vector<unsigned char>& d_;
  std::string path_;
  std::size_t pos_ = 0;
};

constexpr std::uint32_t kRunStateVersion = 1;

// What the DEM run adds to the engine's checkpoint: how to check that a resume continues the
// same run, where its output stands, and the accumulators of /summary.
struct RunState {
  std::string yaml_text;
  std::map<std::string, std::string> parameters;  // flat_parameters()
  int threads = 1;  // of the process that wrote it (a resume may use another count)
  std::int64_t checkpoint_every = 0;
  std::uint64_t spool_length = 0, spool_hash = 0;
  double max_ledger_residual = 0.0;
  std::vector<std::vector<double>> averages;  // samples of each observe::TimeAverage, in a fixed order
  std::string git_describe;
};

std::vector<unsigned char> encode(const RunState& r) {
  Bytes b;
  b.pod(kRunStateVersion);
  b.text(r.yaml_text);
  b.pod(static_cast<std::uint64_t>(r.parameters.size()));
  for (const auto& [k, v] : r.parameters) {
    b.text(k);
    b.text(v);
  }
  b.pod(static_cast<std::int64_t>(r.threads));
  b.pod(r.checkpoint_every);
  b.pod(r.spool_length);
  b.pod(r.spool_hash);
  b.pod(r.max_ledger_residual);
  b.pod(static_cast<std::uint64_t>(r.averages.size()));
  for (const auto& a : r.averages) b.doubles(a);
  b.text(r.git_describe);
  return std::move(b.data);
}

RunState decode(const std::vector<unsigned char>& data, const std::string& path) {
  BytesReader b(data, path);
  if (b.pod<std::uint32_t>() != kRunStateVersion) b.fail();
  RunState r;
  r.yaml_text = b.text();
  const auto n = b.pod<std::uint64_t>();
  if (n > 100000) b.fail();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string key = b.text();
    r.parameters[key] = b.text();
  }
  r.threads = static_cast<int>(b.pod<std::int64_t>());
  r.checkpoint_every = b.pod<std::int64_t>();
  r.spool_length = b.pod<std::uint64_t>();
  r.spool_hash = b.pod<std::uint64_t>();
  r.max_ledger_residual = b.pod<double>();
  const auto m = b.pod<std::uint64_t>();
  if (m > 64) b.fail();
  for (std::uint64_t k = 0; k < m; ++k) r.averages.push_back(b.doubles());
  r.git_describe = b.text();
  if (!b.done()) b.fail();
  return r;
}

// InputError naming what differs between a checkpoint's run and this one, if anything does.
void require_same_run(const RunState& saved, const config::DemConfig& config,
                      const std::string& ckpt_path) {
  const std::string prefix = "checkpoint '" + ckpt_path + "' was written for another run: ";
  const auto now = flat_parameters(config);
  std::string diffs;
  int shown = 0;
  auto add = [&](const std::string& key, const std::string& then, const std::string& here) {
    if (shown++ < 4) {
      diffs += (diffs.empty() ? "" : "; ") + key + " is " + then + " in the checkpoint, " + here +
               " in the config";
    }
  };
  for (const auto& [key, value] : saved.parameters) {
    const auto it = now.find(key);
    if (it == now.end()) {
      add(key, "'" + value + "'", "absent");
    } else if (it->second != value) {
      add(key, "'" + value + "'", "'" + it->second + "'");
    }
  }
  for (const auto& [key, value] : now) {
    if (!saved.parameters.count(key)) add(key, "absent", "'" + value + "'");
  }
  if (shown > 4) diffs += "; and " + std::to_string(shown - 4) + " more";
  if (!diffs.empty()) throw InputError(prefix + diffs);
  if (saved.yaml_text != config.yaml_text) {
    // Equal resolved values, different text (a comment, a default spelt out): the output's
    // /parameters/config_yaml would differ, so this is not the same run either.
    std::istringstream a(saved.yaml_text), b(config.yaml_text);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la));
      const bool gb = static_cast<bool>(std::getline(b, lb));
      if (!ga && !gb) break;
      if (!ga) la = "<end of file>";
      if (!gb) lb = "<end of file>";
      if (la != lb || !ga || !gb) break;
    }
    throw InputError(prefix + "the config text differs at line " + std::to_string(line) +
                     ": '" + la + "' in the checkpoint, '" + lb +
                     "' in the config (the resolved values agree, but the output records the "
                     "text; restore the text or start afresh without --resume)");
  }
  // The thread count may differ: a run gives the same bits for any count (the engine's force
  // sums have a fixed order, tests/unit/threads_test.cpp), so a resume may use another one.
}

void remove_if_present(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

// Test hook: VIBRO_STOP_AFTER_STEPS=N kills the process with SIGKILL right after step N of the
// measuring run (its outputs and checkpoint done), exactly as an external `kill -9` would.
std::int64_t stop_after_steps() {
  const char* s = std::getenv("VIBRO_STOP_AFTER_STEPS");
  if (!s || !*s) return -1;
  char* end = nullptr;
  const long long n = std::strtoll(s, &end, 10);
  if (*end != '\0' || n < 0) {
    throw InputError(std::string("environment variable VIBRO_STOP_AFTER_STEPS is '") + s +
                     "', expected a step count >= 0");
  }
  return n;
}

// Where the writer's calls go: straight into the H5MD file, or (checkpointed runs) into the
// spool that becomes the file at the end.
class RunOutput {
 public:
  RunOutput(io::H5mdWriter* writer, io::OutputSpool* spool) : writer_(writer), spool_(spool) {}
  void observable(const std::string& name, std::int64_t s, double t, double v) {
    if (spool_) {
      spool_->observable(name, s, t, v);
    } else {
      writer_->append_observable(name, s, t, v);
    }
  }
  void frame(std::int64_t s, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
             const std::vector<Vec3>& w) {
    if (spool_) {
      spool_->frame(s, t, x, v, w);
    } else {
      writer_->append_frame(s, t, x, v, w);
    }
  }
  void snapshot(std::int64_t s, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                const std::vector<Vec3>& w, const std::vector<io::SnapshotScalar>& scalars) {
    if (spool_) {
      spool_->snapshot(s, t, x, v, w, scalars);
    } else {
      writer_->append_snapshot(s, t, x, v, w, scalars);
    }
  }

 private:
  io::H5mdWriter* writer_;
  io::OutputSpool* spool_;
};

}  // namespace

std::string checkpoint_path_for(const std::string& out_path) { return out_path + ".ckpt"; }
std::string spool_path_for(const std::string& out_path) { return out_path + ".spool"; }

DemRunSummary run_dem(const config::DemConfig& config, const DemRunOptions& options) {
  io::check_output_path_writable(options.out_path);
  if (!options.final_state_csv.empty()) io::check_output_path_writable(options.final_state_csv);
  if (options.checkpoint_every < 0) {
    throw InputError("--checkpoint-every is " + std::to_string(options.checkpoint_every) +
                     ", expected a step count >= 1 (or 0 for none)");
  }
  const std::int64_t kill_after = stop_after_steps();
  const auto start = Clock::now();
  // Process CPU time (all threads) beside the wall clock: the cost of a run when other jobs
  // share the cores (Snakemake's benchmark files sample it and miss up to 30 s of a job).
  const std::clock_t start_cpu = std::clock();
  const std::string start_utc = utc_now();
  const std::string ckpt_path = checkpoint_path_for(options.out_path);
  const std::string spool_path = spool_path_for(options.out_path);

  // A resume is checked completely (checkpoint, run state, spool) before the scene is built.
  std::optional<io::CheckpointFile> restored;
  std::optional<RunState> saved;
  std::optional<io::OutputSpool> spool;
  if (options.resume) {
    if (std::filesystem::exists(ckpt_path)) {
      restored = io::read_checkpoint_file(ckpt_path);
      saved = decode(restored->attachment, ckpt_path);
      require_same_run(*saved, config, ckpt_path);
      if (restored->config_fingerprint != io::fingerprint(config.yaml_text)) {
        throw InputError("checkpoint '" + ckpt_path + "' is corrupt: its fingerprint does not "
                         "match its own config text");
      }
      if (saved->git_describe != kGitDescribe) {
        std::cerr << "vibro dem: warning: checkpoint '" << ckpt_path << "' was written by vibro "
                  << saved->git_describe << ", this is " << kGitDescribe
                  << "; the continuation is bitwise only if the physics code is unchanged\n";
      }
      spool.emplace(io::OutputSpool::resume(spool_path, saved->spool_length, saved->spool_hash));
    } else {
      std::cerr << "vibro dem: --resume: no checkpoint '" << ckpt_path
                << "' exists; starting from scratch\n";
    }
  }
  const std::int64_t checkpoint_every =
      options.checkpoint_every > 0 ? options.checkpoint_every
                                   : (saved ? saved->checkpoint_every : 0);

  // The preparation (pour, settling, ...) is repeated on a resume: it is a deterministic
  // function of the config (for any thread count), and the checkpoint then overwrites the state.
  auto sim = scenes::build_scene(
      config,
      [&](const std::string& phase, double frac) {
        if (options.progress_to_terminal) {
          std::cerr << "\r" << phase << " " << std::setprecision(3) << 100.0 * frac << " %   "
                    << std::flush;
        }
      },
      options.threads);
  if (options.progress_to_terminal) std::cerr << "\r";
  sim->set_adaptive_threads(options.adaptive_threads);
  // The packing's density and preparation, read before a resume overwrites the state.
  const std::map<std::string, double> packing_record =
      config.kind == "rheometer" ? scenes::rheometer_packing_summary(config, *sim)
                                 : std::map<std::string, double>{};
  if (restored) sim->restore_checkpoint(restored->state);
  const double prepare_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double prepare_cpu_s = cpu_seconds_since(start_cpu);

  // From here the run is valid input. A fresh run invalidates whatever an earlier run of this
  // output left (an old file would look like this run's result if this one were killed).
  const bool spooled = checkpoint_every > 0 || restored.has_value();
  // A run that fails (a write error, an instability) before its first checkpoint leaves a spool
  // nothing can resume from: remove it. With a checkpoint, both stay for --resume.
  struct OrphanSpool {
    const std::string& spool;
    const std::string& ckpt;
    ~OrphanSpool() {
      std::error_code ec;
      if (!std::filesystem::exists(ckpt, ec)) std::filesystem::remove(spool, ec);
    }
  } orphan_spool{spool_path, ckpt_path};
  if (!restored) {
    remove_if_present(ckpt_path);
    remove_if_present(spool_path);
    if (spooled) {
      remove_if_present(options.out_path);
      spool.emplace(io::OutputSpool::create(spool_path));
    }
  }

  const ParticleState& p = sim->particles();
  // Grains are the particles that belong to no body (vane and lid members are not grains).
  std::vector<std::size_t> grains;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sim->body_of(i) < 0) grains.push_back(i);
  }
  const double n = static_cast<double>(grains.size());
  const bool snapshots_on = !config.snapshot_steps.empty();
  // Each particle's body (-1: a free grain) and the bodies' names: the trajectory puts the free
  // grains in /particles/grains and each body's members (vane, glued lid) in their own group.
  std::vector<std::int64_t> body_of(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) body_of[i] = sim->body_of(i);
  std::vector<std::string> body_names;
  for (const auto& b : sim->bodies()) body_names.push_back(b->name());

  // The file's fixed part; written first in both modes so the writer sees the same calls.
  auto write_static = [&](io::H5mdWriter& w) {
    record_parameters(w, config);
    w.set_observable_units(observe::observable_units());
    w.write_static_particle_data(p.radius, p.mass, body_of, body_names);
    if (snapshots_on) w.write_snapshot_static(p.radius, p.mass, body_of, body_names);
  };
  std::optional<io::H5mdWriter> writer;
  if (!spooled) {
    writer.emplace(options.out_path, "vibro", kGitDescribe);
    write_static(*writer);
  }
  RunOutput output(writer ? &*writer : nullptr, spool ? &*spool : nullptr);

  const bool rheometer = config.kind == "rheometer";
  const auto vane = scenes::find_vane(*sim);
  const auto lid = scenes::find_lid(*sim);
  // Averages run over the measurement window [t0, t0 + T] for the rheometer, else the whole run.
  const double t_measure_start = rheometer ? config.rheo.transient_s : 0.0;
  // A fixed order: the checkpoint stores their samples in it.
  constexpr std::size_t kAverages = 7;
  std::array<observe::TimeAverage, kAverages> averages;
  observe::TimeAverage &k_lab = averages[0], &k_container = averages[1], &power = averages[2],
              &contacts = averages[3], &omega_deg = averages[4], &lid_z = averages[5],
              &lid_force = averages[6];
  double max_ledger_residual = 0.0;
  if (saved) {
    if (saved->averages.size() != kAverages) {
      throw InputError("checkpoint '" + ckpt_path + "' is corrupt: it has " +
                       std::to_string(saved->averages.size()) + " accumulators, expected " +
                       std::to_string(kAverages));
    }
    for (std::size_t a = 0; a < kAverages; ++a) averages[a] = observe::TimeAverage(saved->averages[a]);
    max_ledger_residual = saved->max_ledger_residual;
  }
  constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
  const observe::SanityLimits sanity = observe::sanity_limits(config, p, grains, sim->time());

  auto observe = [&]() {
    const std::int64_t s = sim->step_count();
    const double t = sim->time();
    observe::check_sanity(sanity, p, grains, s, t, lid ? std::optional<double>(lid->z()) : std::nullopt);
    double ke_t = 0.0, ke_r = 0.0;
    for (std::size_t i : grains) {
      ke_t += 0.5 * p.mass[i] * p.v[i].squaredNorm();
      ke_r += 0.5 * kSphereInertiaFactor * p.mass[i] * p.radius[i] * p.radius[i] *
              p.omega[i].squaredNorm();
    }
    // Container frame: subtract the moving walls' velocity (vertical) from each grain.
    const double vw = sim->wall_velocity();
    double ke_c = 0.0;
    for (std::size_t i : grains) {
      Vec3 rel = p.v[i];
      rel.z() -= vw;
      ke_c += 0.5 * p.mass[i] * rel.squaredNorm();
    }
    const double k_inst = ke_t / n;
    // Half a step of slack so that the sample at t0 counts despite the clock's rounding.
    if (t >= t_measure_start - 0.5 * sim->dt()) {
      k_lab.add(k_inst);
      k_container.add(ke_c / n);
      power.add(sim->wall_power());
      contacts.add(sim->contact_count());
      if (vane) omega_deg.add(kDegPerRad * vane->angular_velocity());
      if (lid) {
        lid_z.add(lid->z());
        lid_force.add(lid->contact_force_z());
      }
    }
    output.observable("kinetic_energy", s, t, ke_t + ke_r);
    output.observable("kinetic_energy_translational", s, t, ke_t);
    output.observable("kinetic_energy_rotational", s, t, ke_r);
    output.observable("granular_temperature", s, t, k_inst);
    output.observable("granular_temperature_container", s, t, ke_c / n);
    output.observable("wall_power", s, t, sim->wall_power());
    output.observable("wall_displacement", s, t, sim->wall_shift());
    output.observable("contact_count", s, t, sim->contact_count());
    output.observable("wall_contact_count", s, t, sim->wall_contact_count());
    if (vane) {
      output.observable("vane_omega", s, t, kDegPerRad * vane->angular_velocity());
      output.observable("vane_angle", s, t, kDegPerRad * vane->angle());
      output.observable("vane_contact_torque", s, t, vane->contact_torque());
    }
    if (lid) {
      output.observable("lid_z", s, t, lid->z());
      output.observable("lid_velocity", s, t, lid->vz());
      output.observable("lid_contact_force", s, t, lid->contact_force_z());
    }
    if (config.track_energy) {
      const EnergyLedger& L = sim->ledger();
      const double el = sim->elastic_energy();
      output.observable("gravitational_energy", s, t, sim->gravitational_energy());
      output.observable("elastic_energy", s, t, el);
      output.observable("work_gravity", s, t, L.work_gravity);
      output.observable("work_pair_contacts", s, t, L.work_pair);
      output.observable("work_wall_contacts", s, t, L.work_wall_contact);
      output.observable("work_walls_injected", s, t, L.work_walls_injected);
      output.observable("dissipated_energy", s, t, L.dissipated(el));
      output.observable("work_body_contacts", s, t, L.work_body_contacts);
      output.observable("work_body_external", s, t, L.work_body_external);
      // Exact discrete identity: change of kinetic energy (grains and bodies) = works of all
      // forces and loads.
      const double ke_all =
          sim->kinetic_energy_translational() + sim->kinetic_energy_rotational();
      const double residual = (ke_all - L.kinetic_initial) - L.kinetic_change_from_works();
      output.observable("ledger_residual", s, t, residual);
      const double scale =
          std::max(std::abs(L.work_gravity) + std::abs(L.work_pair) + std::abs(L.work_wall_contact) +
                       std::abs(L.work_body_contacts) + std::abs(L.work_body_external),
                   1e-300);
      max_ledger_residual = std::max(max_ledger_residual, std::abs(residual) / scale);
    }
  };
  auto frame = [&]() {
    if (!config.write_trajectory) return;
    output.frame(sim->step_count(), sim->time(), p.x, p.v, p.omega);
  };
  // Every particle, bodies' members included, with the bodies' coordinates.
  auto snapshot = [&]() {
    std::vector<io::SnapshotScalar> scalars;
    if (vane) {
      // In degrees, as the series /observables/vane_angle and vane_omega (the seed's unit).
      scalars.push_back({"vane_angle", "deg", kDegPerRad * vane->angle()});
      scalars.push_back({"vane_omega", "deg s-1", kDegPerRad * vane->angular_velocity()});
    }
    if (lid) {
      scalars.push_back({"lid_z", "m", lid->z()});
      scalars.push_back({"lid_velocity", "m s-1", lid->vz()});
    }
    output.snapshot(sim->step_count(), sim->time(), p.x, p.v, p.omega, scalars);
  };
  auto write_checkpoint = [&]() {
    spool->flush();  // the checkpoint then covers exactly the records written so far
    RunState r;
    r.yaml_text = config.yaml_text;
    r.parameters = flat_parameters(config);
    r.threads = options.threads;
    r.checkpoint_every = checkpoint_every;
    r.spool_length = spool->length();
    r.spool_hash = spool->hash();
    r.max_ledger_residual = max_ledger_residual;
    for (const auto& a : averages) r.averages.push_back(a.samples());
    r.git_describe = kGitDescribe;
    io::write_checkpoint(ckpt_path, sim->save_checkpoint(), io::fingerprint(config.yaml_text),
                         encode(r));
  };

  const std::int64_t first_step = sim->step_count();
  if (!restored) {
    observe();
    frame();
  }
  std::size_t next_snapshot = static_cast<std::size_t>(
      std::upper_bound(config.snapshot_steps.begin(), config.snapshot_steps.end(), first_step) -
      config.snapshot_steps.begin());
  ProgressLine progress(options.progress_to_terminal, config.steps);
  const auto loop_start = Clock::now();
  const std::clock_t loop_start_cpu = std::clock();
  for (std::int64_t k = first_step + 1; k <= config.steps; ++k) {
    sim->step();
    if (k % config.observe_every == 0) observe();
    if (k % config.output_every == 0) frame();
    if (next_snapshot < config.snapshot_steps.size() && config.snapshot_steps[next_snapshot] == k) {
      snapshot();
      ++next_snapshot;
    }
    // The last step's checkpoint lets a run killed while the file is assembled finish at once.
    if (checkpoint_every > 0 && (k % checkpoint_every == 0 || k == config.steps)) {
      write_checkpoint();
    }
    if ((k & 255) == 0 || k == config.steps) progress.update(k, sim->time(), loop_start);
    if (k == kill_after) std::raise(SIGKILL);
  }
  const double loop_s = std::chrono::duration<double>(Clock::now() - loop_start).count();
  const double loop_cpu_s = cpu_seconds_since(loop_start_cpu);
  const double steps_here = static_cast<double>(config.steps - first_step);

  DemRunSummary summary;
  auto& v = summary.values;
  v["steps"] = static_cast<double>(config.steps);
  v["time_s"] = sim->time();
  v["particles"] = n;
  v["K"] = k_lab.mean();
  v["K_stderr"] = k_lab.standard_error();
  v["K_container"] = k_container.mean();
  v["K_container_stderr"] = k_container.standard_error();
  v["wall_power_mean"] = power.mean();
  v["contacts_mean"] = contacts.mean();
  v["neighbor_builds"] = static_cast<double>(sim->neighbor_builds());
  // Wall-clock values of this process (a resumed run: of its part only).
  v["loop_wall_time_s"] = loop_s;
  v["prepare_wall_time_s"] = prepare_s;  // scene building: pouring and settling included
  v["loop_cpu_time_s"] = loop_cpu_s;      // process CPU time, all threads
  v["prepare_cpu_time_s"] = prepare_cpu_s;
  v["particle_steps_per_s"] = loop_s > 0 ? n * steps_here / loop_s : 0.0;
  // With several threads requested, how many steps they stepped (the rest one thread, which
  // the engine's timing found faster, or the preparation's own steps).
  v["multithreaded_steps"] = static_cast<double>(sim->multithreaded_steps());
  if (config.track_energy) {
    v["work_walls_injected"] = sim->ledger().work_walls_injected;
    v["dissipated_energy"] = sim->dissipated_energy();
    v["ledger_max_relative_residual"] = max_ledger_residual;
  }
  if (rheometer) {
    const config::RheometerSpec& r = config.rheo;
    v["measure_samples"] = static_cast<double>(k_lab.count());
    v["gamma"] = config.drive.gamma(config.gravity.norm());
    v["pressure_pa"] = r.pressure_pa;
    v["torque_n_m"] = r.torque_n_m;
    // Kp = p pi r^3: the confinement's energy scale (seed, Sec. III).
    const double kp = r.pressure_pa * std::numbers::pi * r.radius_m * r.radius_m * r.radius_m;
    v["Kp"] = kp;
    v["Kbar"] = v["K"] / kp;
    v["Kbar_stderr"] = v["K_stderr"] / kp;
    for (const auto& [key, value] : packing_record) v[key] = value;
    if (lid) {
      v["lid_z_mean"] = lid_z.mean();
      v["lid_z_stderr"] = lid_z.standard_error();
      v["lid_contact_force_mean"] = lid_force.mean();
      v["lid_weight"] = -lid->weight_z();
    }
    if (vane) {
      const double mean = omega_deg.mean();
      const double se = omega_deg.standard_error();
      v["mean_omega_deg_s"] = mean;
      v["mean_omega_stderr_deg_s"] = se;
      // eta = T / |<Omega>| in N m s / deg (the seed's unit); first-order error propagation.
      v["eta"] = r.torque_n_m / std::abs(mean);
      v["eta_stderr"] = v["eta"] * se / std::abs(mean);
      v["vane_moment_of_inertia"] = vane->moment_of_inertia();
      v["vane_final_angle_deg"] = kDegPerRad * vane->angle();
    }
  }
  // A value without enough samples (a standard error from fewer than 4, a mean of none) is
  // absent from /summary rather than NaN: readers treat a missing key as "not measured".
  std::erase_if(v, [](const auto& kv) { return !std::isfinite(kv.second); });
  if (spooled) {
    // The H5MD file from the spool: the same writer calls, in the same order, as a direct run.
    spool->close();
    writer.emplace(options.out_path, "vibro", kGitDescribe);
    write_static(*writer);
    io::replay_spool(spool_path, *writer);
  }
  std::map<std::string, std::string> summary_units;
  for (const auto& [key, value] : v) {
    if (const std::string unit = observe::summary_unit(key); !unit.empty()) summary_units[key] = unit;
  }
  writer->write_summary(v, {{"scene", config.kind}}, summary_units);
  io::Provenance prov;
  prov.git_describe = kGitDescribe;
  prov.dirty = std::string(kGitDescribe).find("dirty") != std::string::npos;
  prov.compiler = kCompiler;
  prov.build_flags = kBuildFlags;
  prov.threads = options.threads;
  prov.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  prov.hostname = host_name();
  prov.start_time_utc = start_utc;
  prov.resumed_from_step = restored ? first_step : -1;
  writer->write_provenance(prov);
  // Both outputs or neither: the CSV is written completely (its write errors seen) before the
  // HDF5 file is committed, and renamed into place only after it.
  std::optional<io::AtomicOutputFile> final_state;
  if (!options.final_state_csv.empty()) {
    final_state.emplace(io::stage_particles_csv(options.final_state_csv, p));
  }
  writer->finalize();
  if (final_state) {
    try {
      final_state->commit();
    } catch (...) {
      remove_if_present(options.out_path);
      throw;
    }
  }
  if (spooled) {
    // Only now, with the file in place: a run killed before this point resumes from them.
    remove_if_present(ckpt_path);
    remove_if_present(spool_path);
  }
  return summary;
}

}  // namespace vibro::run
