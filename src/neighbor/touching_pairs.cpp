#include "neighbor/touching_pairs.hpp"

namespace vibro {

TouchingSplit split_touching(int e_begin, int e_end, const int* __restrict owner,
                             const int* __restrict partner, const double* __restrict radsum,
                             const double* __restrict x, int* __restrict touching,
                             int* __restrict open) {
  int nt = 0, no = 0;
  for (int e = e_begin; e < e_end; ++e) {
    const double* xi = x + 3 * owner[e];
    const double* xj = x + 3 * partner[e];
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double rsq = (dx * dx + dy * dy) + dz * dz;
    const double rs = radsum[e];
    const int touch = rsq < rs * rs;
    touching[nt] = e;
    open[no] = e;
    nt += touch;
    no += 1 - touch;
  }
  return {nt, no};
}

TouchingSplit split_touching_listed(const int* __restrict entries, int count,
                                    const int* __restrict owner, const double* __restrict radsum,
                                    const double* __restrict x,
                                    const double* __restrict partner_x, int partner_stride,
                                    int* __restrict touching, int* __restrict open) {
  int nt = 0, no = 0;
  for (int q = 0; q < count; ++q) {
    const int e = entries[q];
    const double* xi = x + 3 * owner[e];
    const double* xj = partner_x + static_cast<long>(partner_stride) * q;
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double rsq = (dx * dx + dy * dy) + dz * dz;
    const double rs = radsum[e];
    const int touch = rsq < rs * rs;
    touching[nt] = q;
    open[no] = q;
    nt += touch;
    no += 1 - touch;
  }
  return {nt, no};
}

}  // namespace vibro
