#include "neighbor/pruned_pair_list.hpp"

namespace vibro::inline neighbor {

void PrunedPairList::release_history(VerletList& list) {
  if (!holds_history_) return;
  for (std::size_t m = 0; m < slot_.size(); ++m) list.shear(slot_[m]) = shear_[m];
  holds_history_ = false;
}

std::vector<Vec3> PrunedPairList::merged_history(const VerletList& list) const {
  std::vector<Vec3> out = list.shears();
  if (holds_history_) {
    for (std::size_t m = 0; m < slot_.size(); ++m) out[slot_[m]] = shear_[m];
  }
  return out;
}

void PrunedPairList::prune(VerletList& list, const std::vector<Vec3>& x,
                           const std::vector<double>& radius,
                           const std::vector<double>& contact_mass, double margin_m) {
  release_history(list);
  const std::size_t n = x.size();
  const int count = static_cast<int>(list.pair_count());
  // One flat pass over the list, keeping entries without branches (as split_touching), then the
  // kept entries' constants in a second, vectorisable pass.
  slot_.resize(static_cast<std::size_t>(count));
  dropped_.resize(static_cast<std::size_t>(count));
  const int* __restrict list_owner = list.owners().data();
  const int* __restrict list_partner = list.partners().data();
  const double* __restrict xs = x.data()->data();
  const double* __restrict r = radius.data();
  int kept = 0, dropped = 0;
  for (int k = 0; k < count; ++k) {
    const int i3 = 3 * list_owner[k], j3 = 3 * list_partner[k];
    const double dx = xs[i3] - xs[j3], dy = xs[i3 + 1] - xs[j3 + 1], dz = xs[i3 + 2] - xs[j3 + 2];
    const double cut = r[list_owner[k]] + r[list_partner[k]] + margin_m;
    const int keep = (dx * dx + dy * dy) + dz * dz < cut * cut;
    slot_[kept] = k;
    dropped_[dropped] = k;
    kept += keep;
    dropped += 1 - keep;
  }
  for (int q = 0; q < dropped; ++q) list.shear(dropped_[q]).setZero();
  slot_.resize(static_cast<std::size_t>(kept));
  owner_.resize(slot_.size());
  partner_.resize(slot_.size());
  radsum_.resize(slot_.size());
  reff_.resize(slot_.size());
  meff_.resize(slot_.size());
  shear_.resize(slot_.size());
  const double* __restrict mass = contact_mass.data();
  for (int e = 0; e < kept; ++e) {
    const int i = list_owner[slot_[e]], j = list_partner[slot_[e]];
    owner_[e] = i;
    shear_[e] = list.shear(slot_[e]);
    partner_[e] = j;
    const double ri = r[i], rj = r[j];
    const double radsum = ri + rj;
    radsum_[e] = radsum;
    reff_[e] = ri * rj / radsum;
    meff_[e] = mass[i] * mass[j] / (mass[i] + mass[j]);
  }
  holds_history_ = true;
  offsets_.assign(n + 1, 0);
  for (int e = 0; e < kept; ++e) ++offsets_[owner_[e] + 1];
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
}

}  // namespace vibro::neighbor
