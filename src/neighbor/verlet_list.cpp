#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vibro {

void VerletList::build(const std::vector<Vec3>& x, const std::vector<double>& radius,
                       double skin, const std::vector<int>* group) {
  const std::size_t n = x.size();
  ++builds_;
  new_offsets_.assign(n + 1, 0);
  new_partner_.clear();
  new_shear_.clear();
  if (n == 0) {
    offsets_ = new_offsets_;
    partner_.clear();
    shear_.clear();
    owner_.clear();
    return;
  }

  double rmax = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, radius[i]);
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  double cell = 2.0 * rmax + skin;
  int dims[3];
  std::size_t ncell = 0;
  // Grow cells when the particles are spread thin, so the grid stays O(n) in memory.
  const std::size_t max_cells = std::max<std::size_t>(8 * n, 4096);
  for (;;) {
    for (int d = 0; d < 3; ++d) {
      dims[d] = std::max(1, static_cast<int>(std::min(1e6, (hi[d] - lo[d]) / cell)) + 1);
    }
    ncell = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    if (ncell <= max_cells) break;
    cell *= 1.5;
  }
  cell_head_.assign(ncell, -1);
  cell_next_.assign(n, -1);
  auto cell_coord = [&](const Vec3& p, int d) {
    return std::min(dims[d] - 1, static_cast<int>((p[d] - lo[d]) / cell));
  };
  // Insert in reverse so each cell's chain lists particles in increasing index order.
  for (std::size_t ii = n; ii-- > 0;) {
    const int cx = cell_coord(x[ii], 0), cy = cell_coord(x[ii], 1), cz = cell_coord(x[ii], 2);
    const std::size_t c = (static_cast<std::size_t>(cz) * dims[1] + cy) * dims[0] + cx;
    cell_next_[ii] = cell_head_[c];
    cell_head_[c] = static_cast<int>(ii);
  }

  for (std::size_t i = 0; i < n; ++i) {
    const int first = static_cast<int>(new_partner_.size());
    const int cx = cell_coord(x[i], 0), cy = cell_coord(x[i], 1), cz = cell_coord(x[i], 2);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xc = cx + dx;
          if (xc < 0 || xc >= dims[0]) continue;
          const std::size_t c = (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + xc;
          for (int j = cell_head_[c]; j >= 0; j = cell_next_[j]) {
            if (static_cast<std::size_t>(j) <= i) continue;
            if (group && (*group)[i] >= 0 && (*group)[i] == (*group)[j]) continue;
            const double cut = radius[i] + radius[j] + skin;
            if ((x[i] - x[j]).squaredNorm() < cut * cut) new_partner_.push_back(j);
          }
        }
      }
    }
    std::sort(new_partner_.begin() + first, new_partner_.end());
    new_offsets_[i + 1] = static_cast<int>(new_partner_.size());

    // Carry history over from the old list (both sorted by partner index).
    new_shear_.resize(new_partner_.size(), Vec3::Zero());
    if (i + 1 < offsets_.size()) {
      int k_old = offsets_[i];
      const int k_old_end = offsets_[i + 1];
      for (int k = first; k < new_offsets_[i + 1]; ++k) {
        while (k_old < k_old_end && partner_[k_old] < new_partner_[k]) ++k_old;
        if (k_old < k_old_end && partner_[k_old] == new_partner_[k]) new_shear_[k] = shear_[k_old];
      }
    }
  }
  offsets_.swap(new_offsets_);
  partner_.swap(new_partner_);
  shear_.swap(new_shear_);
  find_owners();
}

void VerletList::find_owners() {
  owner_.resize(partner_.size());
  for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) {
    for (int k = offsets_[i]; k < offsets_[i + 1]; ++k) owner_[k] = static_cast<int>(i);
  }
}

void VerletList::restore(std::vector<int> offsets, std::vector<int> partners,
                         std::vector<Vec3> shears, std::int64_t builds) {
  builds_ = builds;
  offsets_ = std::move(offsets);
  partner_ = std::move(partners);
  shear_ = std::move(shears);
  find_owners();
}

}  // namespace vibro
