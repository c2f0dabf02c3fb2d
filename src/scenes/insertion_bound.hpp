#pragma once
// Refusing a grain count the insertion region cannot hold before trying to insert it: random
// sequential insertion gives up only after 2000 attempts per grain (an hour at the largest
// allowed count), while the answer follows from the volumes. No random packing of equal spheres
// exceeds random close packing (a fraction of ~0.64), so a count whose grains would fill more
// than that of the region is refused at once with the numbers. The cell grid of an insertion's
// overlap test is bounded too: a region of absurd size would overflow its counts or its memory.
#include <cmath>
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

// Cells of one grain diameter the overlap test's grid holds at most: 240 MB of empty buckets,
// where a real pour needs ~1e4.
inline constexpr double kMaxInsertionCells = 1e7;

struct InsertionGrid {
  int nxy, nz;  // cells across (x and y) and up, each with a margin of one on both sides
};

// The grid of cells `cell` wide over a region `width` across and `height` high (m), formed in
// floating point first; InputError naming `key` and describing `region` if it exceeds
// kMaxInsertionCells.
inline InsertionGrid insertion_grid(const std::string& key, double width, double height,
                                    double cell, const std::string& region) {
  const double nxy = std::floor(width / cell) + 3.0;
  const double nz = std::floor(height / cell) + 3.0;
  if (nxy * nxy * nz <= kMaxInsertionCells) {
    return InsertionGrid{static_cast<int>(nxy), static_cast<int>(nz)};
  }
  std::ostringstream s;
  s << "config key '" << key << "': the insertion region " << region << " spans " << nxy * nxy * nz
    << " cells of one grain diameter, expected at most " << kMaxInsertionCells
    << ": make it closer to the grains' own volume (nothing was inserted)";
  throw InputError(s.str());
}

}  // namespace vibro::scenes
