#include "bodies/vertical_slider.hpp"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "core/errors.hpp"

namespace vibro::inline bodies {

VerticalSlider::VerticalSlider(std::vector<int> members, std::vector<Vec3> offsets_m, double z_m,
                               double mass_kg, double gravity_z_m_s2)
    : members_(std::move(members)),
      offsets_(std::move(offsets_m)),
      z_(z_m),
      mass_(mass_kg),
      gz_(gravity_z_m_s2) {
  if (members_.size() != offsets_.size() || members_.empty()) {
    throw InputError("lid: needs one offset per member and at least one member");
  }
  if (!(mass_ > 0.0)) throw InputError("lid: mass must be positive");
}

namespace {

// Whether the node (x, y) lies within max_radius of the axis, decided as std::hypot decides it;
// hypot is called only in a thin shell around the circle where the cheap squared test could
// round differently (the lattice search below tests millions of nodes).
bool within_radius(double x, double y, double max_radius_m) {
  const double rsq = x * x + y * y, rmax_sq = max_radius_m * max_radius_m;
  if (rsq < rmax_sq * (1.0 - 1e-9)) return true;
  if (rsq > rmax_sq * (1.0 + 1e-9)) return false;
  return std::hypot(x, y) <= max_radius_m;
}

// Nodes (i + shift, j + shift) s of the square lattice within max_radius of the axis.
std::vector<Vec3> lattice_nodes(double max_radius_m, double spacing_m, double shift) {
  const int n = static_cast<int>(std::floor(max_radius_m / spacing_m)) + 1;
  std::vector<Vec3> out;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const double x = (i + shift) * spacing_m, y = (j + shift) * spacing_m;
      if (within_radius(x, y, max_radius_m)) out.emplace_back(x, y, 0.0);
    }
  }
  return out;
}

int count_lattice_nodes(double max_radius_m, double spacing_m, double shift) {
  const int n = static_cast<int>(std::floor(max_radius_m / spacing_m)) + 1;
  int count = 0;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const double x = (i + shift) * spacing_m, y = (j + shift) * spacing_m;
      count += within_radius(x, y, max_radius_m) ? 1 : 0;
    }
  }
  return count;
}

}  // namespace

int VerticalSlider::lattice_count(double max_radius_m, double spacing_m, bool centred) {
  return count_lattice_nodes(max_radius_m, spacing_m, centred ? 0.0 : 0.5);
}

LidLattice VerticalSlider::square_lattice(double max_radius_m, int target_count) {
  if (target_count < 1) throw InputError("lid: the member count must be at least 1");
  // The count is a step function of the spacing (a centred lattice has 1 + 4k nodes, one
  // shifted by half a spacing 4k), so both centrings are scanned finely around the area
  // estimate s = R sqrt(pi / N) (steps of 1e-4 relative, +-5 %; the estimate is good to ~1 %).
  const double guess = max_radius_m * std::sqrt(3.141592653589793 / target_count);
  LidLattice best;
  int best_diff = -1;
  for (const bool centred : {true, false}) {
    for (int k = -500; k <= 500; ++k) {
      const double s = guess * (1.0 + 1e-4 * k);
      const int diff = std::abs(lattice_count(max_radius_m, s, centred) - target_count);
      if (best_diff < 0 || diff < best_diff) {
        best_diff = diff;
        best.spacing_m = s;
        best.centred = centred;
      }
    }
  }
  best.offsets_m = lattice_nodes(max_radius_m, best.spacing_m, best.centred ? 0.0 : 0.5);
  return best;
}

void VerticalSlider::set_locked(bool locked) {
  locked_ = locked;
  if (locked_) vz_ = 0.0;
}

double VerticalSlider::members_force_z(const ParticleState& p) const {
  double fz = 0.0;
  for (int i : members_) fz += p.f[i].z();
  return fz;
}

void VerticalSlider::place_members(ParticleState& p, double /*t_s*/) const {
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const int i = members_[k];
    p.x[i] = Vec3(offsets_[k].x(), offsets_[k].y(), z_ + offsets_[k].z());
    p.v[i] = Vec3(0.0, 0.0, vz_);
    p.omega[i].setZero();
  }
}

void VerticalSlider::setup_forces(const ParticleState& p, double /*t_s*/) {
  fz_contacts_ = members_force_z(p);
}

void VerticalSlider::initial_integrate(ParticleState& p, double dt, double /*t_s*/) {
  if (!locked_) {
    vz_ += 0.5 * dt * (fz_contacts_ + mass_ * gz_) / mass_;
    z_ += dt * vz_;
  }
  // Only z and vz change: x, y, vx, vy and omega keep what place_members() gave them (nothing
  // else writes a member's state), which spares 7 of 9 stores per member and step.
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const int i = members_[k];
    p.x[i].z() = z_ + offsets_[k].z();
    p.v[i].z() = vz_;
  }
}

void VerticalSlider::final_integrate(ParticleState& p, double dt, double /*t_s*/) {
  fz_contacts_ = members_force_z(p);
  if (!locked_) vz_ += 0.5 * dt * (fz_contacts_ + mass_ * gz_) / mass_;
  for (int i : members_) p.v[i].z() = vz_;  // vx, vy, omega stay 0 (as initial_integrate)
}

void VerticalSlider::load_state(const std::vector<double>& s) {
  if (s.size() != 4) {
    throw InputError("checkpoint: body " + name() + " state has " + std::to_string(s.size()) +
                     " values, expected 4");
  }
  z_ = s[0];
  vz_ = s[1];
  fz_contacts_ = s[2];
  locked_ = s[3] != 0.0;
}

}  // namespace vibro::bodies
