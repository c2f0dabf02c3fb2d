// The force pass of Simulation: grain-grain contacts (pruned Verlet list, vectorised contact
// law), wall contacts, and their sum with gravity. Every per-grain sum is formed in the order of
// a contact-by-contact loop over the list (pairs by owner, then partner; walls by index), so the
// results do not depend on the blocking, the pruning or the thread count.
#include <algorithm>
#include <cstring>
#include <sstream>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"

namespace vibro {

namespace {

void zero(std::vector<Vec3>& a) {
  std::memset(static_cast<void*>(a.data()), 0, a.size() * sizeof(Vec3));
}

// Keeps the first strictly worst overlap ratio, dividing only where it may be a new maximum.
inline void note_overlap(Simulation::OverlapStats& stats, double overlap, double radius, int i,
                         int j, int wall) {
  if (!(overlap > stats.worst_ratio * radius * (1.0 - 1e-9))) return;
  const double ratio = overlap / radius;
  if (ratio > stats.worst_ratio) {
    stats.worst_ratio = ratio;
    stats.worst_i = i;
    stats.worst_j = j;
    stats.worst_wall = wall;
  }
}

std::string where(std::int64_t step, double t) {
  std::ostringstream s;
  s << "at step " << step << " (t = " << t << " s)";
  return s.str();
}

}  // namespace

void Simulation::compute_forces(bool update_history) {
  // Pair and wall parts are kept apart when the ledger needs them, and summed in one fixed
  // order, (pair + wall) + gravity; without the ledger the same sums are formed in place (the
  // wall part is one per-grain sum added to the pair part) and the kick adds gravity, so a
  // run's bits do not depend on whether the ledger is on.
  pair_forces(update_history);
  wall_forces(update_history);
  if (!direct_forces()) sum_forces(0, p_.size());
}

void Simulation::add_gravity(std::size_t i_begin, std::size_t i_end) {
  for (std::size_t i = i_begin; i < i_end; ++i) p_.f[i] += gravity_mass_[i] * gravity_;
}

void Simulation::sum_forces(std::size_t i_begin, std::size_t i_end) {
  for (std::size_t i = i_begin; i < i_end; ++i) {
    // Bodies apply their own gravity (their mass need not be the members' sum).
    p_.f[i] = f_pair_[i] + f_wall_[i] + gravity_mass_[i] * gravity_;
    p_.torque[i] = t_pair_[i] + t_wall_[i];
  }
}

void Simulation::pair_forces(bool update_history) {
  OverlapStats stats;
  zero(direct_forces() ? p_.f : f_pair_);
  zero(direct_forces() ? p_.torque : t_pair_);
  pair_range(0, p_.size(), update_history, *block_, stats);
  pair_contacts_ = stats.touching;
  check_pair_overlap(stats);
}

void Simulation::check_pair_overlap(const OverlapStats& stats) const {
  if (stats.worst_ratio > max_overlap_ratio_) {
    std::ostringstream s;
    s << "grains " << p_.id[stats.worst_i] << " and " << p_.id[stats.worst_j] << " overlap by "
      << stats.worst_ratio << " of the smaller radius " << where(step_, time()) << " (limit "
      << max_overlap_ratio_
      << "): the time step is too coarse for the impact speeds, or the initial state is bad";
    throw RuntimeFailure(s.str());
  }
}

void Simulation::pair_range(std::size_t i_begin, std::size_t i_end, bool update_history,
                            ContactBlock& b, OverlapStats& stats) {
  pair_range_impl(i_begin, i_end, update_history, b, stats, /*to_entries=*/false);
}

void Simulation::pair_range_to_entries(std::size_t i_begin, std::size_t i_end,
                                       bool update_history, ContactBlock& b,
                                       OverlapStats& stats) {
  pair_range_impl(i_begin, i_end, update_history, b, stats, /*to_entries=*/true);
}

void Simulation::pair_range_impl(std::size_t i_begin, std::size_t i_end, bool update_history,
                                 ContactBlock& b, OverlapStats& stats, bool to_entries) {
  // Touching pairs are gathered into blocks of arrays, the contact law runs vectorised over a
  // block, and the forces are scattered back in list order: the same sums in the same order as
  // a contact-by-contact loop, so the results are identical.
  // With `to_entries` (threads) the forces go to per-entry arrays instead, and
  // gather_pair_forces() forms the same per-grain sums.
  int slot_i[ContactBlock::kSize], slot_j[ContactBlock::kSize], slot_k[ContactBlock::kSize];
  int slot_e[ContactBlock::kSize];
  std::size_t n = 0;
  Vec3* __restrict f = direct_forces() ? p_.f.data() : f_pair_.data();
  Vec3* __restrict t = direct_forces() ? p_.torque.data() : t_pair_.data();
  const double* radius = p_.radius.data();
  auto flush = [&]() {
    hertz_history_block(mat_, dt_, update_history, n, b);
    for (std::size_t m = 0; m < n; ++m) {
      const int i = slot_i[m], j = slot_j[m];
      const Vec3 force(b.fx[m], b.fy[m], b.fz[m]);
      const Vec3 g(b.gx[m], b.gy[m], b.gz[m]);
      if (to_entries) {
        entry_force_[slot_e[m]] = force;
        entry_ncft_[slot_e[m]] = g;
      } else {
        f[i] += force;
        f[j] -= force;
        t[i] -= radius[i] * g;
        t[j] -= radius[j] * g;
      }
      pairs_.shear(slot_k[m]) = Vec3(b.sx[m], b.sy[m], b.sz[m]);
      note_overlap(stats, b.overlap[m], std::min(radius[i], radius[j]), i, j, -1);
    }
    n = 0;
  };
  const Vec3* x = p_.x.data();
  const Vec3* v = p_.v.data();
  const Vec3* w = p_.omega.data();
  // Two passes per block: the contact test over the candidates, compacting the touching ones
  // without a branch (about half touch, in no pattern the CPU could predict), then the gather
  // of their kinematics into the block. A pair that does not touch gets its history zeroed.
  int list_e[ContactBlock::kSize], list_i[ContactBlock::kSize];
  int listed = 0;
  auto gather_and_flush = [&]() {
    for (int q = 0; q < listed; ++q) {
      const int e = list_e[q], i = list_i[q];
      const int j = pruned_.partner(e);
      const int k = pruned_.slot(e);
      const Vec3 del = x[i] - x[j];
      const Vec3 vr = v[i] - v[j];
      const Vec3 ws = radius[i] * w[i] + radius[j] * w[j];
      const Vec3& sh = pairs_.shear(k);
      b.dx[q] = del.x(), b.dy[q] = del.y(), b.dz[q] = del.z();
      b.rsq[q] = del.x() * del.x() + del.y() * del.y() + del.z() * del.z();
      b.vx[q] = vr.x(), b.vy[q] = vr.y(), b.vz[q] = vr.z();
      b.wx[q] = ws.x(), b.wy[q] = ws.y(), b.wz[q] = ws.z();
      b.sx[q] = sh.x(), b.sy[q] = sh.y(), b.sz[q] = sh.z();
      b.radsum[q] = pruned_.radsum(e);
      b.reff[q] = pruned_.reff(e);
      b.meff[q] = pruned_.meff(e);
      slot_i[q] = i;
      slot_j[q] = j;
      slot_k[q] = k;
      slot_e[q] = e;
    }
    n = static_cast<std::size_t>(listed);
    listed = 0;
    flush();
  };
  int touching = 0;
  for (std::size_t i = i_begin; i < i_end; ++i) {
    const Vec3 xi = x[i];
    for (int e = pruned_.begin(i); e < pruned_.end(i); ++e) {
      const int j = pruned_.partner(e);
      const double rsq = (xi - x[j]).squaredNorm();
      const double radsum = pruned_.radsum(e);
      const bool touch = rsq < radsum * radsum;
      if (to_entries) entry_touching_[e] = touch;
      Vec3& shear = pairs_.shear(pruned_.slot(e));
      // Contact open: history dropped (a touching pair's is rewritten by the flush).
      shear.x() = touch ? shear.x() : 0.0;
      shear.y() = touch ? shear.y() : 0.0;
      shear.z() = touch ? shear.z() : 0.0;
      list_e[listed] = e;
      list_i[listed] = static_cast<int>(i);
      listed += touch;
      touching += touch;
      if (listed == static_cast<int>(ContactBlock::kSize)) gather_and_flush();
    }
  }
  stats.touching += touching;
  gather_and_flush();
}

void Simulation::gather_pair_forces(std::size_t i_begin, std::size_t i_end) {
  // Grain p's contributions in the serial loop's order: -F from the owners before it (its
  // incoming entries, by owner), then +F from its own entries.
  for (std::size_t p = i_begin; p < i_end; ++p) {
    const double r = p_.radius[p];
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (int q = pruned_.incoming_begin(p); q < pruned_.incoming_end(p); ++q) {
      const int e = pruned_.incoming(q);
      if (!entry_touching_[e]) continue;
      f -= entry_force_[e];
      t -= r * entry_ncft_[e];
    }
    for (int e = pruned_.begin(p); e < pruned_.end(p); ++e) {
      if (!entry_touching_[e]) continue;
      f += entry_force_[e];
      t -= r * entry_ncft_[e];
    }
    f_pair_[p] = f;
    t_pair_[p] = t;
  }
}

void Simulation::wall_forces(bool update_history) {
  OverlapStats stats;
  const std::size_t nw = walls_.size();
  update_wall_offsets();
  if (wall_zero_pending_ > 0 && !direct_forces()) {
    zero(f_wall_);
    zero(t_wall_);
    --wall_zero_pending_;
  }
  wall_reaction_.assign(nw, 0.0);
  wall_range(0, p_.size(), update_history, *block_, stats, wall_reaction_.data(),
             /*per_entry=*/false);
  for (std::size_t w = 0; w < nw; ++w) {
    if (wall_body_[w] >= 0) bodies_[wall_body_[w]]->set_wall_reaction_z(wall_reaction_[w]);
  }
  wall_contacts_ = stats.touching;
  wall_power_ = stats.power;
  check_wall_overlap(stats);
}

void Simulation::check_wall_overlap(const OverlapStats& stats) const {
  if (stats.worst_ratio > max_overlap_ratio_) {
    std::ostringstream s;
    s << "grain " << p_.id[stats.worst_i] << " overlaps wall " << walls_[stats.worst_wall].name
      << " by " << stats.worst_ratio << " of its radius " << where(step_, time()) << " (limit "
      << max_overlap_ratio_ << ")";
    throw RuntimeFailure(s.str());
  }
}

void Simulation::wall_range(std::size_t i_begin, std::size_t i_end, bool update_history,
                            ContactBlock& b, OverlapStats& stats, double* reaction_z,
                            bool per_entry) {
  // `per_entry` (threads): the drive's power and the carried walls' reactions are written per
  // list entry (+0 where there is none, which adds nothing) and summed in list order later.
  // Only grains with wall candidates are visited; the others keep the zero they were given
  // when the list was built (wall_zero_pending_), or, forming forces in place, nothing is added.
  // The touching contacts go through the vectorised law in blocks, in list order, and each
  // grain's wall force is summed in that order from zero (f_wall_ is the accumulator), so the
  // sums are those of a contact-by-contact loop.
  int slot_i[ContactBlock::kSize], slot_k[ContactBlock::kSize], slot_w[ContactBlock::kSize];
  std::size_t n = 0;
  const Material* block_material = nullptr;
  auto flush = [&]() {
    if (n == 0) return;
    hertz_history_block(*block_material, dt_, update_history, n, b);
    for (std::size_t m = 0; m < n; ++m) {
      const int i = slot_i[m], k = slot_k[m], wi = slot_w[m];
      const double ri = p_.radius[i];
      const Vec3 force(b.fx[m], b.fy[m], b.fz[m]);
      f_wall_[i] += force;
      t_wall_[i] -= ri * Vec3(b.gx[m], b.gy[m], b.gz[m]);
      wall_list_.shear(k) = Vec3(b.sx[m], b.sy[m], b.sz[m]);
      if (wall_body_[wi] < 0) {
        const double power = force.dot(Vec3(0.0, 0.0, wall_vz_now_[wi]));  // the drive's input
        if (per_entry) {
          wall_entry_power_[k] = power;
        } else {
          stats.power += power;
        }
      } else {
        // A carried wall is a degree of freedom, not an input: its work is the body's
        // contact load in the ledger. Only z matters (the body moves along z only).
        if (per_entry) {
          wall_entry_reaction_[k] = force.z();
        } else {
          reaction_z[wi] -= force.z();
        }
      }
      note_overlap(stats, b.overlap[m], ri, i, -1, wi);
    }
    n = 0;
  };
  for (std::size_t i = i_begin; i < i_end; ++i) {
    if (wall_list_.begin(i) == wall_list_.end(i)) continue;
    const double ri = p_.radius[i];
    f_wall_[i].setZero();
    t_wall_[i].setZero();
    for (int k = wall_list_.begin(i); k < wall_list_.end(i); ++k) {
      const int wi = wall_list_.wall(k);
      const Wall& w = walls_[wi];
      if (per_entry) wall_entry_power_[k] = wall_entry_reaction_[k] = 0.0;
      WallContact wc;
      if (!w.contact(p_.x[i], wall_shift_now_[wi], wc) || wc.rsq > ri * ri) {
        wall_list_.shear(k).setZero();
        continue;
      }
      ++stats.touching;
      // A frictionless wall: mu = 0 and no tangential damping leave F_t = 0 and the history 0.
      const Material* material = w.tangential ? &mat_ : &mat_normal_only_;
      if (n > 0 && material != block_material) flush();
      block_material = material;
      const Vec3 vr = p_.v[i] - Vec3(0.0, 0.0, wall_vz_now_[wi]);
      const Vec3 ws = ri * p_.omega[i];
      const Vec3& sh = wall_list_.shear(k);
      b.dx[n] = wc.delta.x(), b.dy[n] = wc.delta.y(), b.dz[n] = wc.delta.z();
      b.rsq[n] = wc.rsq;
      b.vx[n] = vr.x(), b.vy[n] = vr.y(), b.vz[n] = vr.z();
      b.wx[n] = ws.x(), b.wy[n] = ws.y(), b.wz[n] = ws.z();
      b.sx[n] = sh.x(), b.sy[n] = sh.y(), b.sz[n] = sh.z();
      b.radsum[n] = ri;
      b.reff[n] = wall_reduced_radius(ri, wc.curvature_radius);
      b.meff[n] = contact_mass_[i];
      slot_i[n] = static_cast<int>(i);
      slot_k[n] = k;
      slot_w[n] = wi;
      if (++n == ContactBlock::kSize) flush();
    }
  }
  flush();
  if (direct_forces()) {
    for (std::size_t i = i_begin; i < i_end; ++i) {
      if (wall_list_.begin(i) == wall_list_.end(i)) continue;
      p_.f[i] += f_wall_[i];
      p_.torque[i] += t_wall_[i];
    }
  }
}

}  // namespace vibro
