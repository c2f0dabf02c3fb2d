// time.adaptive: the adaptive measuring window's parameters (docs/statistics.md, "Adaptive
// windows"; observe/adaptive_window.hpp applies them in the run loop).
#include <sstream>

#include "config/dem_config_sections.hpp"
#include "core/errors.hpp"

namespace vibro::config::sections {

namespace {

// "is 0.5 s, expected at least <what> = 1 s"
std::string at_least(double v, const std::string& what, double bound) {
  std::ostringstream s;
  s << "is " << v << " s, expected at least " << what << " = " << bound << " s";
  return s.str();
}

// time.adaptive.targets: {K: rel, omega: rel}; absent, the rule's defaults. A quantity the run
// does not record (omega without a vane) is no target of it, as the rule says, so the same
// targets serve runs with and without a vane; a run left with no target is refused.
void parse_targets(YamlMap& a, DemConfig& c) {
  AdaptiveWindowSpec& s = c.adaptive;
  if (a.has("targets")) {
    YamlMap t = a.map("targets");
    const bool k = t.has("K"), omega = t.has("omega");
    s.target_k = k ? t.positive("K") : 0.0;
    s.target_omega = omega ? t.positive("omega") : 0.0;
    t.finish();
    if (!k && !omega) {
      a.fail("targets",
             "is empty, expected relative standard errors of K and/or omega (e.g. {K: 0.05})");
    }
  }
  const bool vane = c.kind == SceneKind::kRheometer && c.rheo.vane;
  if (!vane) s.target_omega = 0.0;
  if (s.target_k == 0.0 && s.target_omega == 0.0) {
    a.fail("targets",
           "has only omega, which this run does not record (it has no vane), expected a target "
           "for K");
  }
}

}  // namespace

void parse_adaptive(YamlMap& time, DemConfig& c) {
  // The rule decides the run's length: a fixed one beside it would be silently ignored.
  for (const char* key : {"transient", "measure", "steps", "duration"}) {
    if (time.has(key)) {
      time.fail(key,
                "is given together with time.adaptive, expected one of the two (an adaptive run "
                "lasts until its rule stops it, at the latest at time.adaptive.cap)");
    }
  }
  YamlMap a = time.map("adaptive");
  AdaptiveWindowSpec& s = c.adaptive;
  s.enabled = true;
  // Each check on its own step: a check time within a step of the run's start or of the
  // previous check would fall on the same step.
  s.min_time_s = a.positive("min_time", s.min_time_s);
  if (s.min_time_s < c.dt_s) a.fail("min_time", at_least(s.min_time_s, "time.dt", c.dt_s));
  s.check_every_s = a.positive("check_every", s.check_every_s);
  if (s.check_every_s < c.dt_s) {
    a.fail("check_every", at_least(s.check_every_s, "time.dt", c.dt_s));
  }
  s.cap_s = a.positive("cap", s.cap_s);
  if (s.cap_s < s.min_time_s) {
    a.fail("cap", at_least(s.cap_s, "time.adaptive.min_time", s.min_time_s));
  }
  s.min_n_eff = a.non_negative("min_n_eff", s.min_n_eff);
  s.max_transient_fraction =
      a.number_in("max_transient_fraction", 0.0, 1.0, s.max_transient_fraction);
  parse_targets(a, c);
  a.finish();
  c.steps = bounded_steps("time.adaptive.cap", s.cap_s, c.dt_s);
}

}  // namespace vibro::config::sections
