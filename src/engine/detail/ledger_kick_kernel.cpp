#include "engine/detail/ledger_kick_kernel.hpp"

namespace vibro::inline engine::inline detail {

namespace {

inline unsigned not_finite(double s) { return static_cast<unsigned>(!(s * 0.0 == 0.0)); }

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

// The arrays as restrict pointers, so that the loops run as vector code.
struct Streams {
  double* __restrict v;
  double* __restrict w;
  double* __restrict f;
  double* __restrict t;
  const double* __restrict vp;
  const double* __restrict wp;
  const double* __restrict fp;
  const double* __restrict fpp;
  const double* __restrict tp;
  const double* __restrict tpp;
  const double* __restrict fw;
  const double* __restrict fwp;
  const double* __restrict tw;
  const double* __restrict twp;
  const double* __restrict g;
  const double* __restrict free;
};

Streams streams_of(const LedgerKickArrays& a) {
  return Streams{a.v,      a.w,           a.f,       a.t,           a.v_prev, a.w_prev,
                 a.f_pair, a.f_pair_prev, a.t_pair,  a.t_pair_prev, a.f_wall, a.f_wall_prev,
                 a.t_wall, a.t_wall_prev, a.gravity, a.free};
}

// Component c: the force sum and the kick (as sum_force_parts_flat and half_kick_flat), then
// the three products (as grain_ledger_terms forms them, component by component).
template <class Factors, bool kMasked>
[[gnu::always_inline]] inline void component(const Streams& s, const Factors& k, std::size_t c,
                                             unsigned& bad, double& pair, double& wall,
                                             double& gravity) {
  const double fc = (s.fp[c] + s.fw[c]) + s.g[c];
  const double tc = s.tp[c] + s.tw[c];
  s.f[c] = fc;
  s.t[c] = tc;
  const double vn = s.v[c] + k.v(c) * fc;
  const double wn = s.w[c] + k.w(c) * tc;
  s.v[c] = vn;
  s.w[c] = wn;
  bad |= not_finite(vn) | not_finite(wn);
  const double sv = s.vp[c] + vn, sw = s.wp[c] + wn;
  pair = (s.fpp[c] + s.fp[c]) * sv + (s.tpp[c] + s.tp[c]) * sw;
  wall = (s.fwp[c] + s.fw[c]) * sv + (s.twp[c] + s.tw[c]) * sw;
  gravity = s.g[c] * sv;
  if (kMasked) {
    pair *= s.free[c];
    wall *= s.free[c];
    gravity *= s.free[c];
  }
}

template <class Factors, bool kMasked>
[[gnu::always_inline]] inline unsigned accumulate(std::size_t c_begin, std::size_t c_end,
                                                  const Streams& s, const Factors& k,
                                                  LedgerLanes& lanes) {
  constexpr std::size_t L = kLedgerLanes;
  unsigned bad = 0;
  double lp[L], lw[L], lg[L];
  for (std::size_t l = 0; l < L; ++l) lp[l] = lanes.pair[l], lw[l] = lanes.wall[l];
  for (std::size_t l = 0; l < L; ++l) lg[l] = lanes.gravity[l];
  std::size_t c = c_begin;
  // Up to the first multiple of L one at a time, then whole rows of L lanes (vector code),
  // then the rest: every component goes to lane c mod L in increasing c.
  for (; c < c_end && c % L != 0; ++c) {
    double p, w, g;
    component<Factors, kMasked>(s, k, c, bad, p, w, g);
    lp[c % L] += p, lw[c % L] += w, lg[c % L] += g;
  }
  for (; c + L <= c_end; c += L) {
#pragma omp simd reduction(| : bad)
    for (std::size_t l = 0; l < L; ++l) {
      double p, w, g;
      component<Factors, kMasked>(s, k, c + l, bad, p, w, g);
      lp[l] += p, lw[l] += w, lg[l] += g;
    }
  }
  for (; c < c_end; ++c) {
    double p, w, g;
    component<Factors, kMasked>(s, k, c, bad, p, w, g);
    lp[c % L] += p, lw[c % L] += w, lg[c % L] += g;
  }
  for (std::size_t l = 0; l < L; ++l) lanes.pair[l] = lp[l], lanes.wall[l] = lw[l];
  for (std::size_t l = 0; l < L; ++l) lanes.gravity[l] = lg[l];
  return bad;
}

template <class Factors, bool kMasked>
[[gnu::always_inline]] inline unsigned store(std::size_t c_begin, std::size_t c_end,
                                             const Streams& s, const Factors& k,
                                             double* __restrict products) {
  unsigned bad = 0;
  for (std::size_t c = c_begin; c < c_end; ++c) {
    component<Factors, kMasked>(s, k, c, bad, products[3 * c], products[3 * c + 1],
                                products[3 * c + 2]);
  }
  return bad;
}

template <class Factors>
[[gnu::always_inline]] inline unsigned dispatch(std::size_t c_begin, std::size_t c_end,
                                                const Streams& s, const Factors& k,
                                                LedgerLanes* lanes, double* products) {
  if (products) {
    return s.free ? store<Factors, true>(c_begin, c_end, s, k, products)
                  : store<Factors, false>(c_begin, c_end, s, k, products);
  }
  return s.free ? accumulate<Factors, true>(c_begin, c_end, s, k, *lanes)
                : accumulate<Factors, false>(c_begin, c_end, s, k, *lanes);
}

}  // namespace

[[gnu::target_clones("avx512f", "avx2", "default")]] unsigned ledger_kick_flat(
    std::size_t c_begin, std::size_t c_end, const LedgerKickArrays& a, const KickFactors& k,
    LedgerLanes* lanes, double* products) {
  const Streams s = streams_of(a);
  if (!k.kv) return dispatch(c_begin, c_end, s, Uniform{k.kv_all, k.kw_all}, lanes, products);
  return dispatch(c_begin, c_end, s, PerComponent{k.kv, k.kw}, lanes, products);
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
