#include "neighbor/wall_list.hpp"

namespace vibro::inline neighbor {

void WallList::build(const std::vector<Vec3>& x, const std::vector<double>& radius,
                     const std::vector<Wall>& walls, double z_shift, double skin) {
  std::vector<double> shifts(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) shifts[w] = walls[w].moving ? z_shift : 0.0;
  build(x, radius, walls, shifts, skin);
}

void WallList::build(const std::vector<Vec3>& x, const std::vector<double>& radius,
                     const std::vector<Wall>& walls, const std::vector<double>& shifts,
                     double skin) {
  const std::size_t n = x.size();
  new_offsets_.assign(n + 1, 0);
  new_wall_.clear();
  new_shear_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double cut = radius[i] + skin;
    int k_old = (i + 1 < offsets_.size()) ? offsets_[i] : 0;
    const int k_old_end = (i + 1 < offsets_.size()) ? offsets_[i + 1] : 0;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      WallContact c;
      if (!walls[w].contact(x[i], shifts[w], c) || c.rsq >= cut * cut) continue;
      new_wall_.push_back(static_cast<int>(w));
      while (k_old < k_old_end && wall_[k_old] < static_cast<int>(w)) ++k_old;
      const bool kept = k_old < k_old_end && wall_[k_old] == static_cast<int>(w);
      new_shear_.push_back(kept ? shear_[k_old] : Vec3::Zero());
    }
    new_offsets_[i + 1] = static_cast<int>(new_wall_.size());
  }
  offsets_.swap(new_offsets_);
  wall_.swap(new_wall_);
  shear_.swap(new_shear_);
  find_grains();
}

void WallList::find_grains() {
  grains_.clear();
  for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) {
    if (offsets_[i + 1] > offsets_[i]) grains_.push_back(static_cast<int>(i));
  }
}

void WallList::restore(std::vector<int> offsets, std::vector<int> walls, std::vector<Vec3> shears) {
  offsets_ = std::move(offsets);
  wall_ = std::move(walls);
  shear_ = std::move(shears);
  find_grains();
}

}  // namespace vibro::neighbor
