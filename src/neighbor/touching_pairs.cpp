#include "neighbor/touching_pairs.hpp"

namespace vibro::inline neighbor {

namespace {

// 1 when the spheres at xi and xj with radius sum rs overlap, |delta|^2 as (dx^2 + dy^2) + dz^2.
inline int touches(const double* xi, const double* xj, double rs) {
  const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
  const double rsq = (dx * dx + dy * dy) + dz * dz;
  return rsq < rs * rs;
}

}  // namespace

TouchingSplit split_touching(int e_begin, int e_end, const int* __restrict owner,
                             const int* __restrict partner, const double* __restrict radsum,
                             const double* __restrict x, int* __restrict touching,
                             int* __restrict open) {
  int nt = 0, no = 0;
  for (int e = e_begin; e < e_end; ++e) {
    const int touch = touches(x + 3 * owner[e], x + 3 * partner[e], radsum[e]);
    touching[nt] = e;
    open[no] = e;
    nt += touch;
    no += 1 - touch;
  }
  return {nt, no};
}

TouchingSplit split_touching_listed(const int* __restrict entries, int count,
                                    const int* __restrict owner, const double* __restrict radsum,
                                    const double* __restrict x, const double* __restrict partner_x,
                                    int partner_stride, int* __restrict touching,
                                    int* __restrict open) {
  int nt = 0, no = 0;
  for (int q = 0; q < count; ++q) {
    const int e = entries[q];
    const int touch =
        touches(x + 3 * owner[e], partner_x + static_cast<long>(partner_stride) * q, radsum[e]);
    touching[nt] = q;
    open[no] = q;
    nt += touch;
    no += 1 - touch;
  }
  return {nt, no};
}

}  // namespace vibro::neighbor
