#pragma once
// The half kicks and the drift of nve/sphere as flat loops over the components of the
// particles' Vec3 arrays (3 doubles each, contiguous), so that they run as vector code. The
// per-component factors repeat each particle's factor three times, or, when every particle has
// the same factors (one grain size and density), are two scalars, which spares streaming two
// arrays; every component gets the same operations as the per-particle form, so the results
// are the same bits either way.
#include <cstddef>

namespace vibro::inline engine::inline detail {

// Kick factors dt/(2m) and dt/(2 I/r^2 ...) per component (kv, kw), or, if kv is null, the
// same kv_all and kw_all for every component.
struct KickFactors {
  const double* kv = nullptr;
  const double* kw = nullptr;
  double kv_all = 0.0, kw_all = 0.0;
};

// For k < count: f[k] += gravity[k] (if gravity is not null), v[k] += kv[k] f[k],
// w[k] += kw[k] t[k]. Returns non-zero if a velocity became non-finite.
unsigned half_kick_flat(std::size_t count, double* v, double* w, double* f, const double* t,
                        const KickFactors& k, const double* gravity);

// v += kv f, w += kw t, x += dt v. Returns non-zero if a velocity became non-finite.
unsigned kick_drift_flat(std::size_t count, double* v, double* w, const double* f, const double* t,
                         const KickFactors& k, double* x, double dt);

// The largest (vx^2 + vy^2) + vz^2 of `n` particles (v: 3 doubles each), or `floor` if larger.
double max_speed_sq_flat(std::size_t n, const double* v, double floor);

// The largest |x_i - x0_i|^2 of `n` particles (3 doubles each), formed as Eigen's squaredNorm
// forms it, (dx^2 + dy^2) + dz^2, or `floor` if larger.
double max_displacement_sq_flat(std::size_t n, const double* x, const double* x0, double floor);

}  // namespace vibro::engine::detail
