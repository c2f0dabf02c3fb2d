#include "engine/detail/kick_kernels.hpp"

namespace vibro::inline engine::inline detail {

namespace {

// inf and NaN survive the product with 0 as NaN, unequal to everything; an integer OR keeps
// the loop free of branches.
inline unsigned not_finite(double s) { return static_cast<unsigned>(!(s * 0.0 == 0.0)); }

// Factor of component k: per component, or one for all (the branch is outside the loops).
struct PerComponent {
  const double* __restrict kv;
  const double* __restrict kw;
  double v(std::size_t k) const { return kv[k]; }
  double w(std::size_t k) const { return kw[k]; }
};
struct Uniform {
  double kv, kw;
  double v(std::size_t) const { return kv; }
  double w(std::size_t) const { return kw; }
};

template <class Factors>
[[gnu::always_inline]] inline unsigned half_kick_body(std::size_t count, double* __restrict v,
                                                      double* __restrict w, double* __restrict f,
                                                      const double* __restrict t, Factors k,
                                                      const double* __restrict gravity) {
  unsigned bad = 0;
  if (gravity) {
    for (std::size_t c = 0; c < count; ++c) f[c] += gravity[c];
  }
  for (std::size_t c = 0; c < count; ++c) {
    v[c] += k.v(c) * f[c];
    w[c] += k.w(c) * t[c];
    bad |= not_finite(v[c]) | not_finite(w[c]);
  }
  return bad;
}

template <class Factors>
[[gnu::always_inline]] inline unsigned kick_drift_body(std::size_t count, double* __restrict v,
                                                       double* __restrict w,
                                                       const double* __restrict f,
                                                       const double* __restrict t, Factors k,
                                                       double* __restrict x, double dt) {
  unsigned bad = 0;
  for (std::size_t c = 0; c < count; ++c) {
    v[c] += k.v(c) * f[c];
    w[c] += k.w(c) * t[c];
    x[c] += dt * v[c];
    bad |= not_finite(v[c]) | not_finite(w[c]);
  }
  return bad;
}

}  // namespace

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned half_kick_flat(
    std::size_t count, double* v, double* w, double* f, const double* t, const KickFactors& k,
    const double* gravity) {
  if (!k.kv) return half_kick_body(count, v, w, f, t, Uniform{k.kv_all, k.kw_all}, gravity);
  return half_kick_body(count, v, w, f, t, PerComponent{k.kv, k.kw}, gravity);
}

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned kick_drift_flat(
    std::size_t count, double* v, double* w, const double* f, const double* t, const KickFactors& k,
    double* x, double dt) {
  if (!k.kv) return kick_drift_body(count, v, w, f, t, Uniform{k.kv_all, k.kw_all}, x, dt);
  return kick_drift_body(count, v, w, f, t, PerComponent{k.kv, k.kw}, x, dt);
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

[[gnu::target_clones("avx512f", "avx2", "default")]] double max_displacement_sq_flat(
    std::size_t n, const double* __restrict x, const double* __restrict x0, double floor) {
  double m = floor;
#pragma omp simd reduction(max : m)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[3 * i] - x0[3 * i], dy = x[3 * i + 1] - x0[3 * i + 1],
                 dz = x[3 * i + 2] - x0[3 * i + 2];
    const double s = (dx * dx + dy * dy) + dz * dz;
    m = s > m ? s : m;
  }
  return m;
}

}  // namespace vibro::engine::detail
