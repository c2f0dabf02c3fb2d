#pragma once
// The second half kick with the energy ledger on, as one flat pass over the components of the
// grains' Vec3 arrays: the force parts are summed into the force (as sum_force_parts_flat
// does), the velocities kicked (as half_kick_flat does), and the ledger's per-component
// products formed while all of them are in registers, instead of three passes over the same
// arrays. The state gets the same bits as the three passes.
//
// The ledger's works are sums of products over every component k of the free grains:
//   pair:    (F_pair'[k] + F_pair[k]) (v'[k] + v[k]) + (T_pair'[k] + T_pair[k]) (w'[k] + w[k])
//   wall:    the same with the wall parts
//   gravity: (m g)[k] (v'[k] + v[k])            (the work of gravity is twice this, times dt/4)
// (' the previous step). v' is not stored: it is the step's first half kick undone,
// v^(n+1/2) - kv F', with F' the force that kick used (f, before this pass overwrites it), so
// it may differ from the v' the step started with in its last bit; the work then differs from
// the stored-v' form by about one rounding of its own size (relative 1e-16 per step, a random
// sign). The products are the per-grain form's; the order of the sum differs: each of
// kLedgerLanes lanes sums the components k = l mod kLedgerLanes in
// increasing k, and the lanes are added in order at the end. The lanes are independent scalar
// sums, so the result does not depend on the instruction set the loop is compiled for, nor (the
// threads store the products and sum them with the same lanes) on the thread count.
#include <cstddef>

#include "engine/detail/kick_kernels.hpp"

namespace vibro::inline engine::inline detail {

inline constexpr std::size_t kLedgerLanes = 24;  // 8 grains x 3 components

// Partial sums of the three works' products, lane by lane; zero to start.
struct LedgerLanes {
  double pair[kLedgerLanes] = {};
  double wall[kLedgerLanes] = {};
  double gravity[kLedgerLanes] = {};
};

// The arrays of one ledger kick (3 doubles per grain, flat; indices are components).
struct LedgerKickArrays {
  double *v, *w;  // kicked in place
  double *f, *t;  // read (F', T' of the first kick), then written: (F_pair + F_wall) + m g,
                  // T_pair + T_wall
  // The previous parts are read, then set to +0: after the step's swap they are the buffers
  // the next pair pass sums into, which then need no clearing pass of their own (the pass
  // would read them again).
  const double* f_pair;
  double* f_pair_prev;
  const double* t_pair;
  double* t_pair_prev;
  const double *f_wall, *f_wall_prev, *t_wall, *t_wall_prev;
  const double* gravity;  // m g per component [N]; null: gravity3[c mod 3] for every grain
  const double* free;     // 1 for a free grain's components, 0 for a body member's; null: all 1
  double gravity3[3] = {0.0, 0.0, 0.0};
};

// Over components [c_begin, c_end): forms f and t, kicks v and w, clears f_pair_prev and
// t_pair_prev, and adds each component's products to lane c mod kLedgerLanes of `lanes`
// (products null) or stores them at products[3 c + {0, 1, 2}] (pair, wall, gravity) for
// ledger_lanes_of_products().
// Returns non-zero if a velocity became non-finite.
unsigned ledger_kick_flat(std::size_t c_begin, std::size_t c_end, const LedgerKickArrays& a,
                          const KickFactors& k, LedgerLanes* lanes, double* products);

// Adds the stored products of components [0, count) to the lanes, as ledger_kick_flat adds
// them: the same sums, bit for bit.
void ledger_lanes_of_products(std::size_t count, const double* products, LedgerLanes& lanes);

// The three works' sums of products (pair, wall, gravity): the lanes added in order.
void ledger_lane_totals(const LedgerLanes& lanes, double totals[3]);

}  // namespace vibro::engine::detail
