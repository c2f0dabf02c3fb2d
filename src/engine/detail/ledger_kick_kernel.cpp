#include "engine/detail/ledger_kick_kernel.hpp"

namespace vibro::inline engine::inline detail {

namespace {

// v * 0 is +-0 for a finite v and NaN otherwise: summed over the components, these probes
// are 0 exactly when every velocity is finite. A sum of doubles vectorises as the lanes do;
// an unsigned flag per component cost the vector loop a quarter of its samples in packing
// the compares' 64-bit masks (perf).
inline double finite_probe(double v, double w) { return v * 0.0 + w * 0.0; }
inline unsigned not_finite(double probe_sum) { return static_cast<unsigned>(!(probe_sum == 0.0)); }

struct PerComponent {
  const double* __restrict kv;
  const double* __restrict kw;
  double v(std::size_t c) const { return kv[c]; }
  double w(std::size_t c) const { return kw[c]; }
};
struct Uniform {
  double kv, kw;
  double v(std::size_t) const { return kv; }
  double w(std::size_t) const { return kw; }
};

// m g of component c: streamed per component, or (one grain kind) the same three values for
// every grain; a row of kLedgerLanes components starts at a multiple of 3, so its lane l is
// component l mod 3.
struct PerComponentGravity {
  const double* __restrict g;
  double at(std::size_t c) const { return g[c]; }
  double in_row(std::size_t c, std::size_t l) const { return g[c + l]; }
};
struct UniformGravity {
  double row[kLedgerLanes];
  explicit UniformGravity(const double g3[3]) {
    for (std::size_t l = 0; l < kLedgerLanes; ++l) row[l] = g3[l % 3];
  }
  double at(std::size_t c) const { return row[c % kLedgerLanes]; }
  double in_row(std::size_t, std::size_t l) const { return row[l]; }
};

// The arrays as restrict pointers, so that the loops run as vector code.
struct Streams {
  double* __restrict v;
  double* __restrict w;
  double* __restrict f;
  double* __restrict t;
  const double* __restrict fp;
  double* __restrict fpp;
  const double* __restrict tp;
  double* __restrict tpp;
  const double* __restrict fw;
  const double* __restrict fwp;
  const double* __restrict tw;
  const double* __restrict twp;
  const double* __restrict free;
};

Streams streams_of(const LedgerKickArrays& a) {
  return Streams{a.v,           a.w,           a.f,           a.t,      a.f_pair,
                 a.f_pair_prev, a.t_pair,      a.t_pair_prev, a.f_wall, a.f_wall_prev,
                 a.t_wall,      a.t_wall_prev, a.free};
}

// Component c: the force sum and the kick (as sum_force_parts_flat and half_kick_flat), then
// the three products (as grain_ledger_terms forms them, component by component), and the
// previous pair parts cleared (LedgerKickArrays). `gc` is m g of the component. The step's
// first velocity v' is the first half kick undone, v - kv F', from the force F' that kick used
// (still in f until this pass overwrites it): no stored copy of v' to stream. `probe` gets
// finite_probe() of the new velocities.
template <class Factors, bool kMasked>
[[gnu::always_inline]] inline void component(const Streams& s, const Factors& k, std::size_t c,
                                             double gc, double& probe, double& pair, double& wall,
                                             double& gravity) {
  const double kv = k.v(c), kw = k.w(c);
  const double vh = s.v[c], wh = s.w[c];
  const double vp = vh - kv * s.f[c], wp = wh - kw * s.t[c];
  const double fc = (s.fp[c] + s.fw[c]) + gc;
  const double tc = s.tp[c] + s.tw[c];
  s.f[c] = fc;
  s.t[c] = tc;
  const double vn = vh + kv * fc;
  const double wn = wh + kw * tc;
  s.v[c] = vn;
  s.w[c] = wn;
  probe += finite_probe(vn, wn);
  const double sv = vp + vn, sw = wp + wn;
  pair = (s.fpp[c] + s.fp[c]) * sv + (s.tpp[c] + s.tp[c]) * sw;
  s.fpp[c] = 0.0;
  s.tpp[c] = 0.0;
  wall = (s.fwp[c] + s.fw[c]) * sv + (s.twp[c] + s.tw[c]) * sw;
  gravity = gc * sv;
  if (kMasked) {
    pair *= s.free[c];
    wall *= s.free[c];
    gravity *= s.free[c];
  }
}

template <class Factors, class Gravity, bool kMasked>
[[gnu::always_inline]] inline unsigned accumulate(std::size_t c_begin, std::size_t c_end,
                                                  const Streams& s, const Factors& k,
                                                  const Gravity& gr, LedgerLanes& lanes) {
  constexpr std::size_t L = kLedgerLanes;
  double probe[L] = {};
  double lp[L], lw[L], lg[L];
  for (std::size_t l = 0; l < L; ++l) lp[l] = lanes.pair[l], lw[l] = lanes.wall[l];
  for (std::size_t l = 0; l < L; ++l) lg[l] = lanes.gravity[l];
  std::size_t c = c_begin;
  // Up to the first multiple of L one at a time, then whole rows of L lanes (vector code),
  // then the rest: every component goes to lane c mod L in increasing c.
  for (; c < c_end && c % L != 0; ++c) {
    double p, w, g;
    component<Factors, kMasked>(s, k, c, gr.at(c), probe[c % L], p, w, g);
    lp[c % L] += p, lw[c % L] += w, lg[c % L] += g;
  }
  // simdlen(8): without it GCC vectorises 16 of the 24 lanes and runs the other 8 as scalar
  // code, which took most of the loop's time (perf); 24 = 3 x 8 leaves no remainder.
  for (; c + L <= c_end; c += L) {
#pragma omp simd simdlen(8)
    for (std::size_t l = 0; l < L; ++l) {
      double p, w, g;
      component<Factors, kMasked>(s, k, c + l, gr.in_row(c, l), probe[l], p, w, g);
      lp[l] += p, lw[l] += w, lg[l] += g;
    }
  }
  for (; c < c_end; ++c) {
    double p, w, g;
    component<Factors, kMasked>(s, k, c, gr.at(c), probe[c % L], p, w, g);
    lp[c % L] += p, lw[c % L] += w, lg[c % L] += g;
  }
  double probes = 0.0;
  for (std::size_t l = 0; l < L; ++l) probes += probe[l];
  for (std::size_t l = 0; l < L; ++l) lanes.pair[l] = lp[l], lanes.wall[l] = lw[l];
  for (std::size_t l = 0; l < L; ++l) lanes.gravity[l] = lg[l];
  return not_finite(probes);
}

template <class Factors, class Gravity, bool kMasked>
[[gnu::always_inline]] inline unsigned store(std::size_t c_begin, std::size_t c_end,
                                             const Streams& s, const Factors& k, const Gravity& gr,
                                             double* __restrict products) {
  double probe = 0.0;
  for (std::size_t c = c_begin; c < c_end; ++c) {
    component<Factors, kMasked>(s, k, c, gr.at(c), probe, products[3 * c], products[3 * c + 1],
                                products[3 * c + 2]);
  }
  return not_finite(probe);
}

template <class Factors, class Gravity>
[[gnu::always_inline]] inline unsigned dispatch(std::size_t c_begin, std::size_t c_end,
                                                const Streams& s, const Factors& k,
                                                const Gravity& gr, LedgerLanes* lanes,
                                                double* products) {
  if (products) {
    return s.free ? store<Factors, Gravity, true>(c_begin, c_end, s, k, gr, products)
                  : store<Factors, Gravity, false>(c_begin, c_end, s, k, gr, products);
  }
  return s.free ? accumulate<Factors, Gravity, true>(c_begin, c_end, s, k, gr, *lanes)
                : accumulate<Factors, Gravity, false>(c_begin, c_end, s, k, gr, *lanes);
}

template <class Gravity>
[[gnu::always_inline]] inline unsigned dispatch_factors(std::size_t c_begin, std::size_t c_end,
                                                        const Streams& s, const KickFactors& k,
                                                        const Gravity& gr, LedgerLanes* lanes,
                                                        double* products) {
  if (!k.kv) return dispatch(c_begin, c_end, s, Uniform{k.kv_all, k.kw_all}, gr, lanes, products);
  return dispatch(c_begin, c_end, s, PerComponent{k.kv, k.kw}, gr, lanes, products);
}

}  // namespace

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned ledger_kick_flat(
    std::size_t c_begin, std::size_t c_end, const LedgerKickArrays& a, const KickFactors& k,
    LedgerLanes* lanes, double* products) {
  const Streams s = streams_of(a);
  if (!a.gravity) {
    return dispatch_factors(c_begin, c_end, s, k, UniformGravity(a.gravity3), lanes, products);
  }
  return dispatch_factors(c_begin, c_end, s, k, PerComponentGravity{a.gravity}, lanes, products);
}

void ledger_lanes_of_products(std::size_t count, const double* products, LedgerLanes& lanes) {
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t l = c % kLedgerLanes;
    lanes.pair[l] += products[3 * c];
    lanes.wall[l] += products[3 * c + 1];
    lanes.gravity[l] += products[3 * c + 2];
  }
}

void ledger_lane_totals(const LedgerLanes& lanes, double totals[3]) {
  totals[0] = totals[1] = totals[2] = 0.0;
  for (std::size_t l = 0; l < kLedgerLanes; ++l) {
    totals[0] += lanes.pair[l];
    totals[1] += lanes.wall[l];
    totals[2] += lanes.gravity[l];
  }
}

}  // namespace vibro::engine::detail
