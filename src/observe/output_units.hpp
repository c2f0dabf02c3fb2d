#pragma once
// The unit of every number a DEM run writes: the scalar series (/observables/<name>/value@unit),
// the /summary values and the /parameters values (/summary/units, /parameters/units). SI, in
// UDUNITS-style text ("m s-1", "1" for a count or a ratio), except the vane's angle and angular
// velocity, which are in degrees as the seed reports Omega (deg, deg s-1, and eta in
// N m s deg-1).
#include <array>
#include <map>
#include <string>

namespace vibro::observe {

// Every series run::run_dem may write, with its unit.
const std::map<std::string, std::string>& observable_units();

// The quantities /summary averages, each with the series NAME_interval_mean of its means over
// the steps between samples (observe::RunObservables, in the order of its averages).
inline constexpr std::array<const char*, 8> kAveragedSeries = {
    "granular_temperature", "granular_temperature_container",
    "wall_power",           "contact_count",
    "vane_omega",           "lid_z",
    "lid_contact_force",    "wall_power_grains"};

// The unit of a /summary value or a /parameters value; empty for a key this file does not know
// (a finished run is never lost for a missing unit; tests/unit/output_units_test.cpp fails).
std::string summary_unit(const std::string& key);
std::string parameter_unit(const std::string& key);

}  // namespace vibro::observe
