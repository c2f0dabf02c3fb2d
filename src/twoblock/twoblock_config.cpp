#include "twoblock/twoblock_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "config/yaml_document.hpp"
#include "core/errors.hpp"

namespace vibro::twoblock {
namespace {

std::string show(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(nothing)";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

[[noreturn]] void fail(const std::string& key, const YAML::Node& value, const std::string& want) {
  throw InputError("config key '" + key + "': got " + show(value) + ", expected " + want);
}

void reject_unknown(const YAML::Node& map, const std::string& where,
                    const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError("config key '" + where + key + "': unknown key (allowed here: " + list +
                       ")");
    }
  }
}

YAML::Node require_map(const YAML::Node& parent, const std::string& key, const std::string& path) {
  const YAML::Node n = parent[key];
  if (!n.IsDefined())
    throw InputError("config key '" + path + "': missing (a mapping is required)");
  if (!n.IsMap()) fail(path, n, "a mapping");
  return n;
}

double as_number(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(key, n, "a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(key, n, "a finite number");
    return v;
  } catch (const YAML::BadConversion&) {
    fail(key, n, "a number");
  }
}

enum class Bound { kPositive, kNonNegative };

double checked(double v, const YAML::Node& n, const std::string& key, Bound b) {
  if (b == Bound::kPositive && !(v > 0.0)) fail(key, n, "a number > 0");
  if (b == Bound::kNonNegative && !(v >= 0.0)) fail(key, n, "a number >= 0");
  return v;
}

double number(const YAML::Node& map, const std::string& key, const std::string& path, Bound b,
              double fallback, bool required) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) {
    if (required) throw InputError("config key '" + path + "': missing (a number is required)");
    return fallback;
  }
  return checked(as_number(n, path), n, path, b);
}

int integer(const YAML::Node& map, const std::string& key, int fallback, int minimum) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return fallback;
  const double v = as_number(n, key);
  if (v != std::floor(v) || v < minimum || v > 1e8) {
    fail(key, n, "an integer >= " + std::to_string(minimum));
  }
  return static_cast<int>(v);
}

// A value list: a number, a list of numbers, or {min, max, n, log}. All entries must be > 0.
std::vector<double> value_list(const YAML::Node& map, const std::string& key,
                               const std::string& path) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) throw InputError("config key '" + path + "': missing");
  std::vector<double> out;
  if (n.IsScalar()) {
    out.push_back(checked(as_number(n, path), n, path, Bound::kPositive));
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      out.push_back(checked(as_number(n[i], item), n[i], item, Bound::kPositive));
    }
    if (out.empty()) fail(path, n, "a non-empty list of numbers > 0");
  } else if (n.IsMap()) {
    reject_unknown(n, path + ".", {"min", "max", "n", "log"});
    const double lo = number(n, "min", path + ".min", Bound::kPositive, 0.0, true);
    const double hi = number(n, "max", path + ".max", Bound::kPositive, 0.0, true);
    if (!n["n"].IsDefined()) throw InputError("config key '" + path + ".n': missing");
    const double count_value = as_number(n["n"], path + ".n");
    if (count_value != std::floor(count_value) || count_value < 1 || count_value > 1e6) {
      fail(path + ".n", n["n"], "an integer >= 1");
    }
    const auto count = static_cast<int>(count_value);
    if (hi < lo) fail(path + ".max", n["max"], "a number >= " + path + ".min");
    if (count == 1 && hi != lo) fail(path + ".n", n["n"], "an integer >= 2 when min != max");
    bool log_spacing = false;
    if (n["log"].IsDefined()) {
      try {
        log_spacing = n["log"].as<bool>();
      } catch (const YAML::BadConversion&) {
        fail(path + ".log", n["log"], "true or false");
      }
    }
    for (int i = 0; i < count; ++i) {
      const double u = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
      out.push_back(log_spacing ? lo * std::pow(hi / lo, u) : lo + (hi - lo) * u);
    }
  } else {
    fail(path, n, "a number, a list of numbers or {min, max, n, log}");
  }
  return out;
}

double beta_value(const YAML::Node& model) {
  const YAML::Node n = model["beta"];
  if (!n.IsDefined()) throw InputError("config key 'model.beta': missing (1 or 1.5 is required)");
  const double b = as_number(n, "model.beta");
  if (b != 1.0 && b != 1.5) fail("model.beta", n, "1 (Hooke) or 1.5 (Hertz)");
  return b;
}

// model, drive and sweep of the two-block model (ModelKind::kTwoBlock).
void parse_two_block_model(const YAML::Node& model, const YAML::Node& drive,
                           const YAML::Node& sweep, TwoBlockConfig& c) {
  c.kind = ModelKind::kTwoBlock;
  reject_unknown(model, "model.", {"kind", "beta", "spring", "k1", "k2", "gamma", "l0", "mass"});
  auto& m = c.two_block;
  m.beta = beta_value(model);
  if (model["spring"].IsDefined()) {
    const YAML::Node n = model["spring"];
    if (!n.IsScalar() || (n.Scalar() != "compression" && n.Scalar() != "length")) {
      fail("model.spring", n, "compression (F = k c^beta) or length (F = k (l0^beta - d^beta))");
    }
    m.law = n.Scalar() == "length" ? SpringLaw::kLength : SpringLaw::kCompression;
  }
  m.k1 = number(model, "k1", "model.k1", Bound::kPositive, 1.0, false);
  m.k2 = number(model, "k2", "model.k2", Bound::kPositive, 1.0, false);
  m.gamma = number(model, "gamma", "model.gamma", Bound::kPositive, 5.0, false);
  m.l0 = number(model, "l0", "model.l0", Bound::kPositive, 1.0, false);
  m.mass = number(model, "mass", "model.mass", Bound::kPositive, 1.0, false);
  reject_unknown(drive, "drive.", {"A", "F_P"});
  c.amplitudes = value_list(drive, "A", "drive.A");
  c.forces = value_list(drive, "F_P", "drive.F_P");
  reject_unknown(sweep, "sweep.", {"f", "Gamma"});
}

// model, drive and sweep of the one-particle model (ModelKind::kOneParticle).
void parse_one_particle_model(const YAML::Node& model, const YAML::Node& drive,
                              const YAML::Node& sweep, TwoBlockConfig& c) {
  c.kind = ModelKind::kOneParticle;
  reject_unknown(model, "model.", {"kind", "beta", "k1", "gamma0", "alpha", "mass"});
  auto& m = c.one_particle;
  m.beta = beta_value(model);
  m.stiffness = number(model, "k1", "model.k1", Bound::kPositive, 1.0, false);
  m.alpha = number(model, "alpha", "model.alpha", Bound::kNonNegative, 0.67, false);
  m.mass = number(model, "mass", "model.mass", Bound::kPositive, 1.0, false);
  c.gamma0_values = value_list(model, "gamma0", "model.gamma0");
  reject_unknown(drive, "drive.", {"A"});
  c.amplitudes = value_list(drive, "A", "drive.A");
  reject_unknown(sweep, "sweep.", {"f"});
}

// sweep: exactly one of f or Gamma (the one-particle model takes f only).
void parse_sweep(const YAML::Node& sweep, const std::string& kind, TwoBlockConfig& c) {
  const bool has_f = sweep["f"].IsDefined();
  const bool has_gamma = sweep["Gamma"].IsDefined();
  if (has_f == has_gamma) {
    fail("sweep", sweep, kind == "two_block" ? "exactly one of 'f' or 'Gamma'" : "the key 'f'");
  }
  c.sweep_variable = has_f ? SweepVariable::kFrequency : SweepVariable::kReducedAcceleration;
  c.sweep_values =
      has_f ? value_list(sweep, "f", "sweep.f") : value_list(sweep, "Gamma", "sweep.Gamma");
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
void parse_run_settings(const YAML::Node& root, TwoBlockConfig& c) {
  auto& s = c.measure;
  s.transient_periods = integer(root, "transient_periods", s.transient_periods, 1);
  s.measure_periods = integer(root, "measure_periods", s.measure_periods, 2);
  s.irregular_periods = integer(root, "irregular_periods", s.irregular_periods, 2);
  s.max_orbit_period = integer(root, "max_orbit_period", s.max_orbit_period, 1);
  s.max_transient_time = number(root, "max_transient_time", "max_transient_time",
                                Bound::kNonNegative, s.max_transient_time, false);
  s.tolerance = number(root, "tolerance", "tolerance", Bound::kPositive, s.tolerance, false);
  if (s.tolerance > 1e-4 || s.tolerance < 1e-14) {
    fail("tolerance", root["tolerance"], "a number in [1e-14, 1e-4]");
  }
  c.energy.transient_periods = s.transient_periods;
  c.energy.measure_periods = s.measure_periods;
  c.energy.tolerance = s.tolerance;
}

}  // namespace

TwoBlockConfig parse_twoblock_config(const YAML::Node& root) {
  if (!root.IsMap()) throw InputError("config: expected a YAML mapping at the top level");
  TwoBlockConfig c;
  reject_unknown(root, "",
                 {"model", "drive", "sweep", "transient_periods", "measure_periods", "tolerance",
                  "max_transient_time", "irregular_periods", "max_orbit_period"});
  const YAML::Node model = require_map(root, "model", "model");
  std::string kind = "two_block";
  if (model["kind"].IsDefined()) {
    if (!model["kind"].IsScalar()) fail("model.kind", model["kind"], "two_block or one_particle");
    kind = model["kind"].Scalar();
    if (kind != "two_block" && kind != "one_particle") {
      fail("model.kind", model["kind"], "two_block or one_particle");
    }
  }
  const YAML::Node drive = require_map(root, "drive", "drive");
  const YAML::Node sweep = require_map(root, "sweep", "sweep");

  if (kind == "two_block") {
    parse_two_block_model(model, drive, sweep, c);
  } else {
    parse_one_particle_model(model, drive, sweep, c);
  }
  parse_sweep(sweep, kind, c);
  check_drive_frequencies(c);
  if (c.kind == ModelKind::kTwoBlock) check_two_block_work(c);
  if (c.kind == ModelKind::kOneParticle) check_one_particle_work(c);
  parse_run_settings(root, c);
  return c;
}

TwoBlockConfig load_twoblock_config(const std::string& path) {
  const YAML::Node root = config::load_one_yaml_document(
      io::read_input_text(path, "config file", io::kMaxConfigBytes), "config file '" + path + "'");
  return parse_twoblock_config(root);
}

}  // namespace vibro::twoblock
