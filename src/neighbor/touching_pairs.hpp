#pragma once
// The contact test of the force loop: which candidate entries [e_begin, e_end) of a pruned pair
// list touch now (|x_i - x_j|^2 < (r_i + r_j)^2, |delta|^2 formed as (dx^2 + dy^2) + dz^2, the
// order the contact law's caller uses). Entry indices are compacted without branches (about
// half the candidates touch, in no pattern a branch predictor could learn): the touching ones
// to `touching`, the others to `open`, each in increasing order.
namespace vibro::inline neighbor {

struct TouchingSplit {
  int touching = 0;  // entries written to `touching`
  int open = 0;      // entries written to `open`
};

// x: positions as 3 doubles per particle. `touching` and `open` need room for e_end - e_begin
// entries each.
TouchingSplit split_touching(int e_begin, int e_end, const int* owner, const int* partner,
                             const double* radsum, const double* x, int* touching, int* open);

// The same test over the listed entries entries[0 .. count), with the partner of entries[q]
// at partner_x + partner_stride * q (a copy of its position); `touching` and `open` receive the
// positions q, in increasing order.
TouchingSplit split_touching_listed(const int* entries, int count, const int* owner,
                                    const double* radsum, const double* x, const double* partner_x,
                                    int partner_stride, int* touching, int* open);

}  // namespace vibro::neighbor
