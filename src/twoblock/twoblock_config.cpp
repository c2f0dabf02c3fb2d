#include "twoblock/twoblock_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "config/yaml_access.hpp"
#include "core/errors.hpp"

// Every check of a key (unknown keys, types, ranges, required keys) is config::YamlMap's
// (config/yaml_access.hpp), the same as the DEM parser's; reading the file (size limit, one
// document, no anchors, aliases or repeated keys) is config::load_config_file's. What is left
// here is the two-block format (which keys, their defaults and bounds) and the checks of the
// physics between keys (drive frequencies, damping, stiffness).
namespace vibro::twoblock {
namespace {

using config::YamlMap;

// A value list (drive.A, drive.F_P, sweep.f, sweep.Gamma, model.gamma0): a number, a list of
// numbers or a range {min, max, n, log}; every value > 0. A range gives n values from min to max,
// evenly spaced (or in log when log is true).
std::vector<double> value_list(YamlMap& parent, const std::string& key) {
  const std::string want = "a positive number, a list of them or {min, max, n, log}";
  if (!parent.has(key)) parent.fail_missing(key, want);
  const YAML::Node n = parent.raw(key);
  if (n.IsScalar()) return {parent.positive(key)};
  if (n.IsSequence()) return parent.positive_numbers(key);
  if (!n.IsMap()) parent.fail(key, "is " + config::describe(n) + ", expected " + want);
  YamlMap range = parent.map(key);
  range.will_read({"min", "max", "n", "log"});
  const double lo = range.positive("min");
  const double hi = range.positive("max");
  const auto count = static_cast<int>(range.integer_in("n", 1, 1000000));
  const bool log_spacing = range.boolean("log", false);
  range.finish();
  if (hi < lo) {
    std::ostringstream s;
    s << "is " << hi << ", expected a number >= " << range.key_path("min") << " (" << lo << ")";
    range.fail("max", s.str());
  }
  if (count == 1 && hi != lo) range.fail("n", "is 1, expected an integer >= 2 when min != max");
  std::vector<double> out;
  for (int i = 0; i < count; ++i) {
    const double u = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    out.push_back(log_spacing ? lo * std::pow(hi / lo, u) : lo + (hi - lo) * u);
  }
  return out;
}

// model.beta: 1 (Hooke) or 1.5 (Hertz), required.
double beta_value(YamlMap& model) {
  const std::string want = "1 (Hooke) or 1.5 (Hertz)";
  if (!model.has("beta")) model.fail_missing("beta", want);
  const double b = model.number("beta");
  if (b != 1.0 && b != 1.5) {
    model.fail("beta", "is " + config::describe(model.raw("beta")) + ", expected " + want);
  }
  return b;
}

// model, drive and sweep of the two-block model (ModelKind::kTwoBlock).
void parse_two_block_model(YamlMap& model, YamlMap& drive, YamlMap& sweep, TwoBlockConfig& c) {
  c.kind = ModelKind::kTwoBlock;
  // Optional keys first: a required key found missing then names only keys nobody reads.
  auto& m = c.two_block;
  m.law = model.choice("spring", {"compression", "length"}, "compression") == "length"
              ? SpringLaw::kLength
              : SpringLaw::kCompression;
  m.k1 = model.positive("k1", 1.0);
  m.k2 = model.positive("k2", 1.0);
  m.gamma = model.positive("gamma", 5.0);
  m.l0 = model.positive("l0", 1.0);
  m.mass = model.positive("mass", 1.0);
  m.beta = beta_value(model);
  model.finish();
  drive.will_read({"A", "F_P"});
  c.amplitudes = value_list(drive, "A");
  c.forces = value_list(drive, "F_P");
  drive.finish();
  // sweep: exactly one of f or Gamma.
  const std::string want = "exactly one of sweep.f or sweep.Gamma";
  const bool has_f = sweep.has("f");
  const bool has_gamma = sweep.has("Gamma");
  if (!has_f && !has_gamma) sweep.fail_missing("f", want);
  if (has_f && has_gamma) {
    sweep.fail("Gamma",
               "is " + config::describe(sweep.raw("Gamma")) + " beside sweep.f, expected " + want);
  }
  c.sweep_variable = has_f ? SweepVariable::kFrequency : SweepVariable::kReducedAcceleration;
  c.sweep_values = value_list(sweep, has_f ? "f" : "Gamma");
  sweep.finish();
}

// model, drive and sweep of the one-particle model (ModelKind::kOneParticle).
void parse_one_particle_model(YamlMap& model, YamlMap& drive, YamlMap& sweep, TwoBlockConfig& c) {
  c.kind = ModelKind::kOneParticle;
  auto& m = c.one_particle;
  m.stiffness = model.positive("k1", 1.0);
  m.alpha = model.non_negative("alpha", 0.67);
  m.mass = model.positive("mass", 1.0);
  model.will_read({"beta", "gamma0"});
  m.beta = beta_value(model);
  c.gamma0_values = value_list(model, "gamma0");
  model.finish();
  c.amplitudes = value_list(drive, "A");
  drive.finish();
  // sweep: f only (a Gamma sweep needs the two-block model's F_P).
  c.sweep_variable = SweepVariable::kFrequency;
  c.sweep_values = value_list(sweep, "f");
  sweep.finish();
}

// The drive frequencies the sweep asks for, each with the key and value that gave it: f itself,
// or f = sqrt(Gamma F_P / A) (Gamma = A f^2 / F_P) for every drive of a Gamma sweep.
struct AskedFrequency {
  double f;
  std::string origin;  // "config key 'sweep.f' is 1e-10" or the Gamma and drive that gave f
};
std::vector<AskedFrequency> asked_frequencies(const TwoBlockConfig& c) {
  std::vector<AskedFrequency> out;
  for (const double v : c.sweep_values) {
    if (c.sweep_variable == SweepVariable::kFrequency) {
      std::ostringstream s;
      s << "config key 'sweep.f' is " << v;
      out.push_back({v, s.str()});
      continue;
    }
    for (const double a : c.amplitudes) {
      for (const double fp : c.forces) {
        std::ostringstream s;
        s << "config key 'sweep.Gamma' is " << v << " (at drive.A = " << a << ", drive.F_P = " << fp
          << ": f = sqrt(Gamma F_P / A) = " << std::sqrt(v * fp / a) << ")";
        out.push_back({std::sqrt(v * fp / a), s.str()});
      }
    }
  }
  return out;
}

// Drive frequencies the integration cannot follow, refused before any case runs: a period or an
// acceleration that does not fit a double (f = 1e-300 printed a row marked converged), or a
// period so long against the springs' natural period that every drive period takes ~1e9 steps
// (f = 1e-10 never ended). The natural frequency uses the stiffest spring at the largest
// compression (the drive amplitude, or the compression F_P holds): sqrt(beta k c^(beta-1) / m).
// The bound, 1e4 natural periods per drive period, is ~250 times the seed's figures' ratio.
void check_drive_frequencies(const TwoBlockConfig& c) {
  const bool two = c.kind == ModelKind::kTwoBlock;
  const double beta = two ? c.two_block.beta : c.one_particle.beta;
  const double k_max = two ? std::max(c.two_block.k1, c.two_block.k2) : c.one_particle.stiffness;
  const double k_min = two ? std::min(c.two_block.k1, c.two_block.k2) : c.one_particle.stiffness;
  const double mass = two ? c.two_block.mass : c.one_particle.mass;
  double compression = *std::max_element(c.amplitudes.begin(), c.amplitudes.end());
  for (const double fp : c.forces)
    compression = std::max(compression, std::pow(fp / k_min, 1.0 / beta));
  const double f0 =
      std::sqrt(beta * k_max * std::pow(compression, beta - 1.0) / mass) / (2.0 * std::numbers::pi);
  const double a_max = *std::max_element(c.amplitudes.begin(), c.amplitudes.end());
  for (const AskedFrequency& q : asked_frequencies(c)) {
    const double omega = 2.0 * std::numbers::pi * q.f;
    const double period = 1.0 / q.f;
    std::ostringstream msg;
    if (!std::isnormal(q.f) || !std::isfinite(period) || !std::isnormal(omega * omega) ||
        !std::isfinite(a_max * omega * omega)) {
      msg << q.origin << ": the drive's period 1/f = " << period
          << " or acceleration A (2 pi f)^2 = " << a_max * omega * omega
          << ", expected a frequency whose period and drive acceleration are finite, normal "
             "numbers (nothing was computed)";
      throw InputError(msg.str());
    }
    // (The one-particle model has its own bound on the same ratio, naming model.k1.)
    if (two && std::isfinite(f0) && f0 > 0.0 && !(f0 / q.f <= 1e4)) {
      msg << q.origin << ": the drive period 1/f = " << period << " is " << f0 / q.f
          << " times the springs' natural period 2 pi sqrt(m / (beta k c^(beta-1))) = " << 1.0 / f0
          << ", expected at most 1e4 (the integration follows every oscillation of the springs: "
             "a case would need ~"
          << 40.0 * f0 / q.f << " steps per drive period); raise the frequency";
      throw InputError(msg.str());
    }
  }
}

// The two-block model's damping bound (see the comment inside).
void check_two_block_work(const TwoBlockConfig& c) {
  // The same stiffness as in the one-particle model below: the integration time grows about
  // linearly with gamma (0.2 s at the seed's 5, 1.5 s at 2000 for the fuzz seed), and a fuzzed
  // gamma = 9.2e18 never finished. The bound is 80 times the seed's value.
  const auto& m = c.two_block;
  const double limit = 200.0 * 2.0 * std::sqrt(std::max(m.k1, m.k2) * m.mass);
  if (!(m.gamma <= limit)) {
    std::ostringstream msg;
    msg << "config key 'model.gamma' is " << m.gamma << ", expected at most " << limit
        << " (200 times critical damping 2 sqrt(max(k1, k2) mass)); the model is not "
           "integrated that far into the overdamped regime";
    throw InputError(msg.str());
  }
}

// The one-particle model's stiffness and damping bounds (see the comments inside).
void check_one_particle_work(const TwoBlockConfig& c) {
  // gamma = gamma0 f^alpha far above critical damping makes the ODE stiff: the explicit
  // integrator then needs ~gamma/omega steps per period and a case runs for minutes (a fuzzed
  // gamma0 = 5000 did not finish in 30 s). 200 times critical (2 sqrt(k m)) is ~10x beyond the
  // seed's range (gamma0 up to 16 at f <= 1).
  const auto& m = c.one_particle;
  const double f_max = *std::max_element(c.sweep_values.begin(), c.sweep_values.end());
  const double g0_max = *std::max_element(c.gamma0_values.begin(), c.gamma0_values.end());
  const double gamma_max = g0_max * std::pow(f_max, m.alpha);
  // A spring far stiffer than the drive makes the integrator follow its fast oscillation,
  // ~omega_0 / omega steps a drive period (fuzz_long case 16276: k1 = 1e20 did not finish).
  // omega_0 = sqrt(k_eff / m) with k_eff = beta k1 A^(beta - 1), the stiffness at the drive
  // amplitude; 1e4 drive periods' worth of oscillations is ~100 times the seed's ratio.
  const double a_max = *std::max_element(c.amplitudes.begin(), c.amplitudes.end());
  const double f_min = *std::min_element(c.sweep_values.begin(), c.sweep_values.end());
  const double k_eff = m.beta * m.stiffness * std::pow(a_max, m.beta - 1.0);
  const double stiffness_ratio = std::sqrt(k_eff / m.mass) / (2.0 * std::numbers::pi * f_min);
  if (!(stiffness_ratio <= 1e4)) {
    std::ostringstream msg;
    msg << "config key 'model.k1' is " << m.stiffness << ": the spring's natural frequency "
        << "sqrt(beta k1 A^(beta - 1) / mass) is " << stiffness_ratio
        << " times the lowest drive frequency (A = " << a_max << ", f = " << f_min
        << "), expected at most 1e4 (the integration follows every oscillation)";
    throw InputError(msg.str());
  }
  const double limit = 200.0 * 2.0 * std::sqrt(m.stiffness * m.mass);
  if (!(gamma_max <= limit)) {
    std::ostringstream msg;
    msg << "config key 'model.gamma0': gamma = gamma0 f^alpha reaches " << gamma_max
        << " (gamma0 = " << g0_max << ", f = " << f_max << "), expected at most " << limit
        << " (200 times critical damping 2 sqrt(k1 mass)); the model is not integrated that "
           "far into the overdamped regime";
    throw InputError(msg.str());
  }
}

// The integration and measurement settings at the top level.
void parse_run_settings(YamlMap& top, TwoBlockConfig& c) {
  constexpr std::int64_t kMaxPeriods = 100000000;  // 1e8
  auto& s = c.measure;
  const auto periods = [&](const std::string& key, int fallback, int minimum) {
    return static_cast<int>(top.integer_in(key, minimum, kMaxPeriods, fallback));
  };
  s.transient_periods = periods("transient_periods", s.transient_periods, 1);
  s.measure_periods = periods("measure_periods", s.measure_periods, 2);
  s.irregular_periods = periods("irregular_periods", s.irregular_periods, 2);
  s.max_orbit_period = periods("max_orbit_period", s.max_orbit_period, 1);
  s.max_transient_time = top.non_negative("max_transient_time", s.max_transient_time);
  s.tolerance = top.number_in("tolerance", 1e-14, 1e-4, s.tolerance);
  c.energy.transient_periods = s.transient_periods;
  c.energy.measure_periods = s.measure_periods;
  c.energy.tolerance = s.tolerance;
}

}  // namespace

TwoBlockConfig parse_twoblock_config(const YAML::Node& root) {
  YamlMap top(root, "");
  TwoBlockConfig c;
  parse_run_settings(top, c);  // the optional keys first (see parse_two_block_model)
  top.will_read({"model", "drive", "sweep"});
  YamlMap model = top.required_map("model");
  YamlMap drive = top.required_map("drive");
  YamlMap sweep = top.required_map("sweep");
  if (model.choice("kind", {"two_block", "one_particle"}, "two_block") == "two_block") {
    parse_two_block_model(model, drive, sweep, c);
  } else {
    parse_one_particle_model(model, drive, sweep, c);
  }
  check_drive_frequencies(c);
  if (c.kind == ModelKind::kTwoBlock) check_two_block_work(c);
  if (c.kind == ModelKind::kOneParticle) check_one_particle_work(c);
  top.finish();
  return c;
}

TwoBlockConfig load_twoblock_config(const std::string& path) {
  return parse_twoblock_config(config::load_config_file(path));
}

}  // namespace vibro::twoblock
