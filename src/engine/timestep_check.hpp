#pragma once
// Is dt fine enough? Hertz contact F = K d^(3/2) with K = kn sqrt(R*) lasts
//   t_c = 2.94 d_max / v,  d_max = (5 m* v^2 / (4 K))^(2/5)
// for an impact at relative speed v (the stiffest expected contact: two grains at the config's
// max_impact_velocity). The drive period 1/f must also be resolved.
#include <string>
#include <vector>

namespace vibro::inline engine {

double hertz_contact_time(double kn, double reduced_radius, double reduced_mass, double speed);

struct TimestepVerdict {
  double contact_time_s = 0.0;
  double steps_per_contact = 0.0;
  double steps_per_period = 0.0;  // infinite without drive
  std::vector<std::string> warnings;
  std::string error;  // non-empty: refuse
};

// Refuses fewer than 10 steps per contact or drive period; warns below 20.
TimestepVerdict check_timestep(double dt, double kn, double reduced_radius, double reduced_mass,
                               double speed, double drive_frequency_hz);

}  // namespace vibro::engine
