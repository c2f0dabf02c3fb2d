#pragma once
// Half Verlet list of grain pairs built from a linked-cell grid, with the tangential contact
// history stored in an array parallel to the list. A pair (i, j), i < j, is listed when
// |x_i - x_j| < r_i + r_j + skin. On a rebuild the history of pairs still listed is carried
// over by matching partner indices (partners are sorted per particle), so it survives rebuilds;
// the force loop zeroes it when a contact opens.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace vibro::inline neighbor {

class VerletList {
 public:
  // `group`, if given, holds a group index per particle (-1: none); pairs within one group (the
  // members of one rigid body) are not listed.
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
             const std::vector<int>* group = nullptr);

  std::size_t pair_count() const { return partner_.size(); }
  int begin(std::size_t i) const { return offsets_[i]; }
  int end(std::size_t i) const { return offsets_[i + 1]; }
  int partner(int k) const { return partner_[k]; }
  const std::vector<int>& owners() const { return owner_; }  // per entry: its i
  Vec3& shear(int k) { return shear_[k]; }
  const Vec3& shear(int k) const { return shear_[k]; }
  std::int64_t build_count() const { return builds_; }

  // Raw access for checkpointing.
  const std::vector<int>& offsets() const { return offsets_; }
  const std::vector<int>& partners() const { return partner_; }
  const std::vector<Vec3>& shears() const { return shear_; }
  void restore(std::vector<int> offsets, std::vector<int> partners, std::vector<Vec3> shears,
               std::int64_t builds);

 private:
  std::vector<int> offsets_{0};
  std::vector<int> owner_, partner_;
  std::vector<Vec3> shear_;
  void find_owners();
  // Scratch reused between builds.
  std::vector<int> cell_start_, cell_fill_, cell_of_, sorted_index_, sorted_group_;
  std::vector<double> sorted_xyzr_;
  std::vector<int> new_offsets_, new_partner_;
  std::vector<Vec3> new_shear_;
  std::int64_t builds_ = 0;
};

}  // namespace vibro::neighbor
