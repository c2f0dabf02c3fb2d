#include "observe/kinetic_sums.hpp"

namespace vibro::observe {

namespace {

constexpr std::size_t kLanes = 8;

inline void add_grain(const double* v, double m, double& m_v2, double& m_vz) {
  m_v2 += m * ((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]);
  m_vz += m * v[2];
}

}  // namespace

// Eight independent sums the compiler may run as one vector each (a single chain of dependent
// additions cost 3.3 us a step for 2600 grains against 1.3 us, measured on this loop).
[[gnu::target_clones("avx512f", "avx2", "default")]] KineticSums kinetic_sums(const double* v,
                                                                              const double* mass,
                                                                              std::size_t n) {
  double m_v2[kLanes] = {}, m_vz[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l)
      add_grain(v + 3 * (i + l), mass[i + l], m_v2[l], m_vz[l]);
  }
  for (; i < n; ++i) add_grain(v + 3 * i, mass[i], m_v2[i % kLanes], m_vz[i % kLanes]);
  KineticSums s;
  for (std::size_t l = 0; l < kLanes; ++l) {
    s.m_v2 += m_v2[l];
    s.m_vz += m_vz[l];
  }
  return s;
}

}  // namespace vibro::observe
