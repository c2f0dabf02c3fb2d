#include "engine/timestep_check.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace vibro::inline engine {

double hertz_contact_time(double kn, double reduced_radius, double reduced_mass, double speed) {
  const double k = kn * std::sqrt(reduced_radius);
  const double d_max = std::pow(5.0 * reduced_mass * speed * speed / (4.0 * k), 0.4);
  return 2.94 * d_max / speed;
}

TimestepVerdict check_timestep(double dt, double kn, double reduced_radius, double reduced_mass,
                               double speed, double drive_frequency_hz) {
  TimestepVerdict v;
  v.contact_time_s = hertz_contact_time(kn, reduced_radius, reduced_mass, speed);
  v.steps_per_contact = v.contact_time_s / dt;
  v.steps_per_period = drive_frequency_hz > 0.0 ? 1.0 / (drive_frequency_hz * dt)
                                                : std::numeric_limits<double>::infinity();
  std::ostringstream s;
  if (v.steps_per_contact < 10.0) {
    s << "time.dt = " << dt << " s resolves the Hertz contact time " << v.contact_time_s
      << " s (impact at " << speed << " m/s) with only " << v.steps_per_contact
      << " steps, expected at least 10 (20 recommended): use dt <= " << v.contact_time_s / 20;
    v.error = s.str();
  } else if (v.steps_per_period < 10.0) {
    s << "time.dt = " << dt << " s resolves the drive period " << 1.0 / drive_frequency_hz
      << " s with only " << v.steps_per_period << " steps, expected at least 10";
    v.error = s.str();
  } else {
    if (v.steps_per_contact < 20.0) {
      std::ostringstream w;
      w << "time.dt = " << dt << " s gives " << v.steps_per_contact
        << " steps per Hertz contact (t_c = " << v.contact_time_s << " s), fewer than 20";
      v.warnings.push_back(w.str());
    }
    if (v.steps_per_period < 20.0) {
      std::ostringstream w;
      w << "time.dt = " << dt << " s gives " << v.steps_per_period
        << " steps per drive period, fewer than 20";
      v.warnings.push_back(w.str());
    }
  }
  return v;
}

}  // namespace vibro::engine
