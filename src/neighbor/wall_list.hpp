#pragma once
// For each grain, the walls within radius + skin at the last rebuild, with the grain-wall
// tangential history. Most grains touch no wall, so the force loop visits only these candidates
// instead of testing every grain against every wall every step.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/wall.hpp"

namespace vibro::inline neighbor {

class WallList {
 public:
  // `z_shift` is the moving walls' current displacement.
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius,
             const std::vector<Wall>& walls, double z_shift, double skin);
  // Each wall w translated by shifts[w] (walls carried by a body have their own).
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius,
             const std::vector<Wall>& walls, const std::vector<double>& shifts, double skin);

  int begin(std::size_t i) const { return offsets_[i]; }
  int end(std::size_t i) const { return offsets_[i + 1]; }
  int wall(int k) const { return wall_[k]; }
  // The grains with at least one entry, increasing: the force loop visits only these (about a
  // sixth of the grains in the rheometer, scattered through the arrays).
  const std::vector<int>& grains() const { return grains_; }
  Vec3& shear(int k) { return shear_[k]; }
  const Vec3& shear(int k) const { return shear_[k]; }

  const std::vector<int>& offsets() const { return offsets_; }
  const std::vector<int>& walls() const { return wall_; }
  const std::vector<Vec3>& shears() const { return shear_; }
  void restore(std::vector<int> offsets, std::vector<int> walls, std::vector<Vec3> shears);

 private:
  std::vector<int> offsets_{0};
  std::vector<int> wall_;
  std::vector<Vec3> shear_;
  std::vector<int> grains_;
  std::vector<int> new_offsets_, new_wall_;
  void find_grains();
  std::vector<Vec3> new_shear_;
};

}  // namespace vibro::neighbor
