#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vibro::inline neighbor {

void VerletList::build(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                       const std::vector<int>* group) {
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
  auto cell_coord = [&](const Vec3& p, int d) {
    return std::min(dims[d] - 1, static_cast<int>((p[d] - lo[d]) / cell));
  };
  // Particles sorted by cell (a counting sort, increasing index within a cell), with their
  // positions, radii and groups copied in that order: a row of three neighbouring cells along x
  // is then one contiguous range, scanned without branches.
  cell_start_.assign(ncell + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = cell_coord(x[i], 0), cy = cell_coord(x[i], 1), cz = cell_coord(x[i], 2);
    cell_of_[i] = (cz * dims[1] + cy) * dims[0] + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  sorted_index_.resize(n);
  sorted_xyzr_.resize(4 * n);
  sorted_group_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int q = cell_fill_[static_cast<std::size_t>(cell_of_[i])]++;
    sorted_index_[q] = static_cast<int>(i);
    sorted_xyzr_[4 * q] = x[i].x();
    sorted_xyzr_[4 * q + 1] = x[i].y();
    sorted_xyzr_[4 * q + 2] = x[i].z();
    sorted_xyzr_[4 * q + 3] = radius[i];
    sorted_group_[q] = group ? (*group)[i] : -1;
  }
  const int* __restrict idx = sorted_index_.data();
  const double* __restrict xyzr = sorted_xyzr_.data();
  const int* __restrict grp = sorted_group_.data();

  for (std::size_t i = 0; i < n; ++i) {
    const int first = static_cast<int>(new_partner_.size());
    const int c = cell_of_[i];
    const int cx = c % dims[0], cy = (c / dims[0]) % dims[1], cz = c / (dims[0] * dims[1]);
    const int x_lo = std::max(cx - 1, 0), x_hi = std::min(cx + 1, dims[0] - 1);
    const double xi = x[i].x(), yi = x[i].y(), zi = x[i].z(), ri = radius[i];
    const int gi = group ? (*group)[i] : -1;
    const int self = static_cast<int>(i);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1); ++z) {
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1); ++y) {
        const int row = (z * dims[1] + y) * dims[0];
        const int q_begin = cell_start_[static_cast<std::size_t>(row + x_lo)];
        const int q_end = cell_start_[static_cast<std::size_t>(row + x_hi) + 1];
        const std::size_t base = new_partner_.size();
        new_partner_.resize(base + static_cast<std::size_t>(q_end - q_begin));
        int* __restrict out = new_partner_.data() + base;
        int kept = 0;
        for (int q = q_begin; q < q_end; ++q) {
          const int j = idx[q];
          // The same |x_i - x_j|^2, formed as (dx^2 + dy^2) + dz^2, and the same cut as a
          // pair-by-pair test, so the list holds the same pairs.
          const double dx = xi - xyzr[4 * q], dy = yi - xyzr[4 * q + 1], dz = zi - xyzr[4 * q + 2];
          const double cut = ri + xyzr[4 * q + 3] + skin;
          const bool same_group = gi >= 0 && gi == grp[q];
          const int keep = (j > self) & !same_group & ((dx * dx + dy * dy) + dz * dz < cut * cut);
          out[kept] = j;
          kept += keep;
        }
        new_partner_.resize(base + static_cast<std::size_t>(kept));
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

}  // namespace vibro::neighbor
