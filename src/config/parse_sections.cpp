// The sections of a DEM config after the scene: material, time, gravity, drive, neighbour
// list, output and stability.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "config/dem_config_sections.hpp"
#include "config/yaml_document.hpp"
#include "core/errors.hpp"
#include "io/particles_csv.hpp"

namespace vibro::config::sections {

// The number of steps `seconds` lasts at `dt_s`, refused (naming `key`) above kMaxRunSteps: a
// huge duration would otherwise overflow the int64 step counter (llround of 1e20 is undefined
// and gave -9.2e18 steps) or start a run that could never end.
std::int64_t bounded_steps(const std::string& key_path, double seconds, double dt_s) {
  const double steps = seconds / dt_s;
  if (!(steps <= static_cast<double>(kMaxRunSteps))) {
    std::ostringstream s;
    s << "config key '" << key_path << "' is " << seconds << " s, which at time.dt = " << dt_s
      << " s is " << steps << " steps; expected at most " << static_cast<double>(kMaxRunSteps)
      << " steps";
    throw InputError(s.str());
  }
  return static_cast<std::int64_t>(std::llround(steps));
}

namespace {

// output.snapshots: a list of times of the measuring run, each at the nearest step.
void parse_snapshots(YamlMap& out, DemConfig& c) {
  const YAML::Node list = out.raw("snapshots");
  if (!list.IsSequence() || list.size() == 0) {
    out.fail("snapshots", "is " + describe(list) + ", expected a non-empty list of times [s]");
  }
  const double t_end = static_cast<double>(c.steps) * c.dt_s;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string element = "element " + std::to_string(k);
    double t = 0.0;
    try {
      t = list[k].as<double>();
    } catch (const YAML::Exception&) {
      out.fail("snapshots", element + " is " + describe(list[k]) + ", expected a time [s]");
    }
    std::ostringstream what;
    what << std::setprecision(17);
    if (!std::isfinite(t) || t <= 0.0) {
      what << element << " is " << t << ", expected a positive time [s]";
      out.fail("snapshots", what.str());
    }
    if (t > t_end * (1.0 + 1e-12)) {
      what << element << " is " << t << " s, expected a time within the run (it lasts " << t_end
           << " s)";
      out.fail("snapshots", what.str());
    }
    const auto step = std::min<std::int64_t>(std::llround(t / c.dt_s), c.steps);
    if (!c.snapshot_times_s.empty() && t <= c.snapshot_times_s.back()) {
      what << element << " is " << t << ", expected times in increasing order (after "
           << c.snapshot_times_s.back() << ")";
      out.fail("snapshots", what.str());
    }
    if (!c.snapshot_steps.empty() && step == c.snapshot_steps.back()) {
      what << element << " is " << t << " s, which falls on the same step (" << step
           << ") as the previous time " << c.snapshot_times_s.back() << " s; expected times at "
           << "least one time step (" << c.dt_s << " s) apart";
      out.fail("snapshots", what.str());
    }
    c.snapshot_times_s.push_back(t);
    c.snapshot_steps.push_back(step);
  }
}

}  // namespace

// material: the contact law's constants (SI units, the seed's values by default).
void parse_material(YamlMap& top, DemConfig& c) {
  YamlMap mat = top.map("material");
  c.material.kn = mat.positive("kn", c.material.kn);
  c.material.kt = mat.positive("kt", c.material.kt);
  c.material.gamma_n = mat.non_negative("gamma_n", c.material.gamma_n);
  c.material.gamma_t = mat.non_negative("gamma_t", c.material.gamma_t);
  c.material.mu = mat.non_negative("mu", c.material.mu);
  c.material.tangential_damping = mat.boolean("tangential_damping", true);
  mat.finish();
}

// time: dt and the run's length (steps or duration; a rheometer's transient + measure; with
// time.adaptive its cap), each phase bounded by kMaxRunSteps.
void parse_time(YamlMap& top, DemConfig& c) {
  YamlMap time = top.map("time");
  c.dt_s = time.positive("dt", 1e-5);
  const bool adaptive = time.has("adaptive");
  if (adaptive) {
    parse_adaptive(time, c);
  } else if (c.kind == SceneKind::kRheometer) {
    // The run is the transient t0 followed by the measurement window T.
    if (time.has("steps") || time.has("duration")) {
      time.fail(time.has("steps") ? "steps" : "duration",
                "is given, but a rheometer run lasts time.transient + time.measure");
    }
    c.rheo.transient_s = time.positive("transient", c.rheo.transient_s);
    c.rheo.measure_s = time.positive("measure", c.rheo.measure_s);
    bounded_steps("time.transient", c.rheo.transient_s, c.dt_s);
    bounded_steps("time.measure", c.rheo.measure_s, c.dt_s);
    c.steps = bounded_steps("time.transient + time.measure", c.rheo.transient_s + c.rheo.measure_s,
                            c.dt_s);
  }
  if (c.kind == SceneKind::kRheometer) {
    // The preparation phases run at the same dt (scenes/rheometer.cpp); the compaction lasts a
    // whole number of drive periods, at most one period more than its time.
    const RheometerSpec& r = c.rheo;
    bounded_steps("scene.prepare.settle_time", r.settle_time_s, c.dt_s);
    bounded_steps("scene.prepare.compact.time", r.compact_time_s + 1.0 / r.compact_frequency_hz,
                  c.dt_s);
    bounded_steps("scene.prepare.rest_time", r.rest_time_s, c.dt_s);
    bounded_steps("scene.prepare.lid_settle_time", r.lid_settle_time_s, c.dt_s);
  }
  if (c.kind == SceneKind::kShakenBox)
    bounded_steps("scene.settle_time", c.box.settle_time_s, c.dt_s);
  if (!adaptive && c.kind != SceneKind::kRheometer) {
    const bool has_steps = time.has("steps"), has_duration = time.has("duration");
    if (has_steps == has_duration) {
      time.fail("steps", "give exactly one of 'steps' or 'duration'");
    } else if (has_steps) {
      c.steps = time.integer("steps");
      if (c.steps < 0 || c.steps > kMaxRunSteps) {
        time.fail("steps",
                  "is " + std::to_string(c.steps) + (c.steps < 0 ? " (negative)" : " (too many)") +
                      ", expected an integer in [0, " + std::to_string(kMaxRunSteps) + "]");
      }
    } else {
      c.steps = bounded_steps("time.duration", time.positive("duration"), c.dt_s);
    }
  }
  c.max_impact_velocity_m_s = time.positive("max_impact_velocity", 1.0);
  time.finish();
}

void check_grain_speeds(const DemConfig& c) {
  // dt is checked against impacts at max_impact_velocity (scenes/scene_builder.cpp), so a grain
  // that starts faster would meet contacts the check never resolved (and tunnel through them).
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const ParticleSpec& p = c.particles[i];
    const double speed = p.v.norm() + p.omega.norm() * p.radius_m;
    if (!(speed <= c.max_impact_velocity_m_s)) {
      std::ostringstream s;
      s << "config key 'scene.particles[" << i << "].v' (grain id " << p.id
        << "): speed |v| + |omega| r = " << speed
        << " m/s, expected at most time.max_impact_velocity = " << c.max_impact_velocity_m_s
        << " m/s (raise it to allow faster grains; dt is checked "
        << "against it)";
      throw InputError(s.str());
    }
  }
}

// gravity: a 3-vector [m/s^2], bounded by the speed it adds in one step.
void parse_gravity(YamlMap& top, DemConfig& c) {
  c.gravity = top.vec3("gravity", Vec3(0.0, 0.0, -9.81));
  // Gravity adds |g| dt to a grain's speed in every step: more than time.max_impact_velocity in
  // one step and a grain resting on a wall strikes it faster than dt was checked for. (Found by
  // the fuzzer: |g| = 1e300 overflowed |g|^2, giving a NaN runaway bound in `dem` and "inf" in
  // the LAMMPS export with exit 0; |g| = 1e10 m/s^2 pushed grains through the walls.)
  const double gravity_step_m_s = std::hypot(c.gravity.x(), c.gravity.y(), c.gravity.z()) * c.dt_s;
  if (!(gravity_step_m_s <= c.max_impact_velocity_m_s)) {
    std::ostringstream s;
    s << "config key 'gravity': |g| dt = " << gravity_step_m_s
      << " m/s (the speed gravity adds in one step), expected at most time.max_impact_velocity = "
      << c.max_impact_velocity_m_s << " m/s (the speed dt is checked for)";
    throw InputError(s.str());
  }
}

// drive: dz = A sin(2 pi f t + phase) + offset of the moving walls (a rheometer's from
// scene.amplitude and scene.frequency), bounded by the walls' peak speed.
void parse_drive(YamlMap& top, DemConfig& c) {
  YamlMap drive = top.map("drive");
  c.drive.amplitude_m = drive.non_negative("amplitude", 0.0);
  c.drive.frequency_hz = drive.non_negative("frequency", 0.0);
  if (c.drive.amplitude_m > 0.0 && !(c.drive.frequency_hz > 0.0)) {
    drive.fail("frequency", "must be positive when the amplitude is");
  }
  c.drive.phase_rad = drive.number("phase", 0.0);
  c.drive.offset_m = drive.number("offset", 0.0);
  c.drive.velocity =
      drive.choice("velocity", {"analytic", "backward_difference"}, "analytic") == "analytic"
          ? WallVelocity::kAnalytic
          : WallVelocity::kBackwardDifference;
  drive.finish();
  if (c.kind == SceneKind::kRheometer) {
    // The measuring run's drive comes from scene.amplitude / scene.frequency.
    if (c.drive.amplitude_m != 0.0 || c.drive.frequency_hz != 0.0) {
      throw InputError(
          "config key 'drive' is given for a rheometer scene, expected the drive in "
          "scene.amplitude and scene.frequency");
    }
    c.drive.amplitude_m = c.rheo.amplitude_m;
    c.drive.frequency_hz = c.rheo.frequency_hz;
  }
  // The walls hit grains at up to their peak speed 2 pi f A; dt is checked for impacts up to
  // time.max_impact_velocity only, so a faster drive is not resolved (an amplitude of 1e6 m
  // gave K = 1e9 J with exit 0).
  auto check_wall_speed = [&](const std::string& keys, double amplitude_m, double frequency_hz) {
    const double speed = 2.0 * std::numbers::pi * frequency_hz * amplitude_m;
    if (!(speed <= c.max_impact_velocity_m_s)) {
      std::ostringstream s;
      s << "config keys '" << keys << "' (A = " << amplitude_m << " m, f = " << frequency_hz
        << " Hz) move the walls at up to 2 pi f A = " << speed
        << " m/s, expected at most time.max_impact_velocity = " << c.max_impact_velocity_m_s
        << " m/s (the speed dt is checked for; raise it to allow a faster drive)";
      throw InputError(s.str());
    }
  };
  if (c.kind == SceneKind::kRheometer) {
    check_wall_speed("scene.amplitude, scene.frequency", c.drive.amplitude_m, c.drive.frequency_hz);
    check_wall_speed("scene.prepare.compact.amplitude, scene.prepare.compact.frequency",
                     c.rheo.compact_amplitude_m, c.rheo.compact_frequency_hz);
  } else {
    check_wall_speed("drive.amplitude, drive.frequency", c.drive.amplitude_m, c.drive.frequency_hz);
  }
}

// neighbor: the Verlet skin and the optional prune margin [m].
void parse_neighbor(YamlMap& top, DemConfig& c) {
  YamlMap nb = top.map("neighbor");
  c.skin_m = nb.positive("skin", 1e-3);
  // Optional and exact (a pair left out cannot touch): only the speed changes with it.
  c.prune_margin_m = nb.has("prune_margin") ? nb.positive("prune_margin") : 0.0;
  if (nb.has("prune_margin") && c.prune_margin_m > c.skin_m) {
    nb.fail("prune_margin", "expected at most neighbor.skin (" + std::to_string(c.skin_m) +
                                " m): the pruned list is taken from the Verlet list");
  }
  nb.finish();
}

// output: trajectory and observable cadences, energy ledger, snapshots.
void parse_output(YamlMap& top, DemConfig& c) {
  YamlMap out = top.map("output");
  c.output_every = out.integer("every", 1000);
  if (c.output_every <= 0) out.fail("every", "expected a positive integer");
  c.observe_every = out.integer("observe_every", std::min<std::int64_t>(100, c.output_every));
  if (c.observe_every <= 0) out.fail("observe_every", "expected a positive integer");
  c.track_energy = out.boolean("energy", true);
  c.write_trajectory = out.boolean("trajectory", true);
  if (out.has("snapshots")) parse_snapshots(out, c);
  out.finish();
}

// stability: the largest overlap / radius a run accepts.
void parse_stability(YamlMap& top, DemConfig& c) {
  YamlMap stab = top.map("stability");
  c.max_overlap_ratio = stab.positive("max_overlap_ratio", 0.5);
  stab.finish();
}

}  // namespace vibro::config::sections
