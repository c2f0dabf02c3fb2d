#pragma once
// Refusing a grain count the insertion region cannot hold before trying to insert it: random
// sequential insertion gives up only after 2000 attempts per grain (an hour at the largest
// allowed count), while the answer follows from the volumes. No random packing of equal spheres
// exceeds random close packing (a fraction of ~0.64), so a count whose grains would fill more
// than that of the region is refused at once with the numbers.
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace vibro::scenes {

inline constexpr double kRandomClosePacking = 0.64;

// InputError naming `key` if `count` spheres of `radius` fill more than kRandomClosePacking of
// `region_volume`; `region` describes the region and `remedy` what to change.
inline void check_insertion_fraction(const std::string& key, std::int64_t count, double radius,
                                     double region_volume, const std::string& region,
                                     const std::string& remedy) {
  const double grain_volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  const double fraction = static_cast<double>(count) * grain_volume / region_volume;
  if (region_volume > 0.0 && fraction <= kRandomClosePacking) return;
  std::ostringstream s;
  s << "config key '" << key << "' is " << count << ": " << count << " grains of radius " << radius
    << " m (" << static_cast<double>(count) * grain_volume << " m^3) would fill " << fraction
    << " of the insertion region " << region << " (" << region_volume << " m^3), expected at most "
    << kRandomClosePacking << " (random close packing); " << remedy << " (nothing was inserted)";
  throw InputError(s.str());
}

}  // namespace vibro::scenes
