#pragma once
// <mu> as a function of the drive frequency at fixed (A, F_P), and its minimum over f.
#include <vector>

#include "twoblock/mu_measurement.hpp"
#include "twoblock/two_block_model.hpp"

namespace vibro::twoblock {

struct SweepPoint {
  double frequency = 0.0;
  double reduced_acceleration = 0.0;  // Gamma = A f^2 / F_P
  MuResult result;
};

// One measurement per frequency; p.frequency is ignored.
std::vector<SweepPoint> sweep_mu(TwoBlockParameters p, const std::vector<double>& frequencies,
                                 const MeasureSettings& s);

struct MuMinimum {
  SweepPoint best;             // the minimum, measured with the convergence check
  bool at_sweep_edge = false;  // the grid minimum sat on the first or last frequency
  bool refined = false;        // Brent ran (not when the grid minimum is irregular)
  int evaluations = 0;         // number of <mu> measurements spent
};

// Coarse sweep over `frequencies` (no convergence check, for speed), then a Brent search in
// log f on the bracket around the grid minimum (skipped when that point is irregular), then one
// checked measurement at the result.
MuMinimum find_mu_min(TwoBlockParameters p, const std::vector<double>& frequencies,
                      const MeasureSettings& s);

}  // namespace vibro::twoblock
