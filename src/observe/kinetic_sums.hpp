#pragma once
// The two sums the per-step averages need from the grains' velocities (RunObservables::
// accumulate_step, every step): sum m |v|^2 and sum m v_z over a contiguous range of grains, in
// 8 lanes (grain k in lane k mod 8) added in lane order at the end, so the value is the same for
// every instruction set the loop is compiled for.
#include <cstddef>

namespace vibro::observe {

struct KineticSums {
  double m_v2 = 0.0;  // sum m |v|^2 [J] (twice the kinetic energy)
  double m_vz = 0.0;  // sum m v_z [kg m/s]
};

// v: 3 doubles per grain; mass: one per grain; n grains.
KineticSums kinetic_sums(const double* v, const double* mass, std::size_t n);

}  // namespace vibro::observe
