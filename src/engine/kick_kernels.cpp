#include "engine/kick_kernels.hpp"

namespace vibro {

namespace {

// inf and NaN survive the product with 0 as NaN, unequal to everything; an integer OR keeps
// the loop free of branches.
inline unsigned not_finite(double s) { return static_cast<unsigned>(!(s * 0.0 == 0.0)); }

}  // namespace

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned half_kick_flat(
    std::size_t count, double* __restrict v, double* __restrict w, double* __restrict f,
    const double* __restrict t, const double* __restrict kv, const double* __restrict kw,
    const double* __restrict gravity) {
  unsigned bad = 0;
  if (gravity) {
    for (std::size_t k = 0; k < count; ++k) f[k] += gravity[k];
  }
  for (std::size_t k = 0; k < count; ++k) {
    v[k] += kv[k] * f[k];
    w[k] += kw[k] * t[k];
    bad |= not_finite(v[k]) | not_finite(w[k]);
  }
  return bad;
}

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned kick_drift_flat(
    std::size_t count, double* __restrict v, double* __restrict w, const double* __restrict f,
    const double* __restrict t, const double* __restrict kv, const double* __restrict kw,
    double* __restrict x, double dt, double* __restrict v_prev, double* __restrict w_prev) {
  if (v_prev) {
    for (std::size_t k = 0; k < count; ++k) {
      v_prev[k] = v[k];
      w_prev[k] = w[k];
    }
  }
  unsigned bad = 0;
  for (std::size_t k = 0; k < count; ++k) {
    v[k] += kv[k] * f[k];
    w[k] += kw[k] * t[k];
    x[k] += dt * v[k];
    bad |= not_finite(v[k]) | not_finite(w[k]);
  }
  return bad;
}

[[gnu::target_clones("avx512f", "avx2", "default")]] double max_speed_sq_flat(
    std::size_t n, const double* __restrict v, double floor) {
  // A maximum's order is free, so the loop runs as vector code with partial maxima.
  double m = floor;
#pragma omp simd reduction(max : m)
  for (std::size_t i = 0; i < n; ++i) {
    const double* c = v + 3 * i;
    const double s = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    m = s > m ? s : m;
  }
  return m;
}

}  // namespace vibro
