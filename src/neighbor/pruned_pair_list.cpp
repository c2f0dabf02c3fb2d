#include "neighbor/pruned_pair_list.hpp"

namespace vibro {

void PrunedPairList::prune(VerletList& list, const std::vector<Vec3>& x,
                           const std::vector<double>& radius,
                           const std::vector<double>& contact_mass, double margin_m,
                           bool with_incoming) {
  const std::size_t n = x.size();
  offsets_.assign(n + 1, 0);
  owner_.clear();
  partner_.clear();
  slot_.clear();
  radsum_.clear();
  reff_.clear();
  meff_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const double mi = contact_mass[i];
    for (int k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.partner(k);
      const double rj = radius[j];
      const double cut = ri + rj + margin_m;
      if ((xi - x[j]).squaredNorm() < cut * cut) {
        owner_.push_back(static_cast<int>(i));
        partner_.push_back(j);
        slot_.push_back(k);
        const double radsum = ri + rj;
        radsum_.push_back(radsum);
        reff_.push_back(ri * rj / radsum);
        meff_.push_back(mi * contact_mass[j] / (mi + contact_mass[j]));
      } else {
        list.shear(k).setZero();
      }
    }
    offsets_[i + 1] = static_cast<int>(slot_.size());
  }
  if (!with_incoming) {
    in_offsets_.clear();
    in_entry_.clear();
    return;
  }
  // Counting sort by partner; owners are visited in increasing order, so each partner's
  // entries come out sorted by owner.
  in_offsets_.assign(n + 1, 0);
  for (int j : partner_) ++in_offsets_[j + 1];
  for (std::size_t j = 0; j < n; ++j) in_offsets_[j + 1] += in_offsets_[j];
  in_fill_.assign(in_offsets_.begin(), in_offsets_.end() - 1);
  in_entry_.resize(partner_.size());
  for (int m = 0; m < static_cast<int>(partner_.size()); ++m) {
    in_entry_[in_fill_[partner_[m]]++] = m;
  }
}

}  // namespace vibro
