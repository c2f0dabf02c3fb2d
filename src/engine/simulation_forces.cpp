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
#include "engine/force_part_kernels.hpp"
#include "engine/simulation.hpp"
#include "neighbor/touching_pairs.hpp"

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
  // (pair + wall) + m g per grain; bodies apply their own gravity (their mass need not be the
  // members' sum), so a member's m g is 0 here.
  const std::size_t c = 3 * i_begin;
  sum_force_parts_flat(3 * (i_end - i_begin), p_.f.data()->data() + c, p_.torque.data()->data() + c,
                       f_pair_.data()->data() + c, f_wall_.data()->data() + c, gravity3_.data() + c,
                       t_pair_.data()->data() + c, t_wall_.data()->data() + c);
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
  // The candidates are tested in chunks (split_touching: branch-free), the touching ones are
  // gathered into blocks of arrays, the contact law runs vectorised over a block, and the
  // forces are scattered back in list order: the same sums in the same order as a
  // contact-by-contact loop, so the results are identical. A pair that does not touch gets its
  // history zeroed. With `to_entries` (threads) the forces go to per-entry arrays instead, and
  // gather_pair_forces() forms the same per-grain sums.
  constexpr int kBlock = static_cast<int>(ContactBlock::kSize);
  Vec3* __restrict f = direct_forces() ? p_.f.data() : f_pair_.data();
  Vec3* __restrict t = direct_forces() ? p_.torque.data() : t_pair_.data();
  const double* __restrict radius = p_.radius.data();
  const Vec3* __restrict x = p_.x.data();
  const Vec3* __restrict v = p_.v.data();
  const Vec3* __restrict w = p_.omega.data();
  const int* __restrict owner = pruned_.owners();
  const int* __restrict partner = pruned_.partners();
  const double* __restrict radsum = pruned_.radsums();
  const double* __restrict reff = pruned_.reffs();
  const double* __restrict meff = pruned_.meffs();
  Vec3* __restrict shear = pruned_.shear_data();  // per entry
  // Touching entries waiting for a block (fewer than kBlock between chunks, so a chunk of
  // kBlock candidates fits), and the open entries of the current chunk.
  int listed_e[2 * kBlock];
  int open_e[kBlock];
  int listed = 0;
  auto gather_and_flush = [&](int n) {
    for (int q = 0; q < n; ++q) {
      const int e = listed_e[q];
      const int i = owner[e], j = partner[e];
      const Vec3 del = x[i] - x[j];
      const Vec3 vr = v[i] - v[j];
      const Vec3 ws = radius[i] * w[i] + radius[j] * w[j];
      const Vec3& sh = shear[e];
      b.dx[q] = del.x(), b.dy[q] = del.y(), b.dz[q] = del.z();
      b.rsq[q] = del.x() * del.x() + del.y() * del.y() + del.z() * del.z();
      b.vx[q] = vr.x(), b.vy[q] = vr.y(), b.vz[q] = vr.z();
      b.wx[q] = ws.x(), b.wy[q] = ws.y(), b.wz[q] = ws.z();
      b.sx[q] = sh.x(), b.sy[q] = sh.y(), b.sz[q] = sh.z();
      b.radsum[q] = radsum[e];
      b.reff[q] = reff[e];
      b.meff[q] = meff[e];
    }
    hertz_history_block(mat_, dt_, update_history, static_cast<std::size_t>(n), b);
    for (int m = 0; m < n; ++m) {
      const int e = listed_e[m];
      const int i = owner[e], j = partner[e];
      const Vec3 force(b.fx[m], b.fy[m], b.fz[m]);
      const Vec3 g(b.gx[m], b.gy[m], b.gz[m]);
      if (to_entries) {
        entry_force_[e] = force;
        entry_ncft_[e] = g;
      } else {
        f[i] += force;
        f[j] -= force;
        t[i] -= radius[i] * g;
        t[j] -= radius[j] * g;
      }
      shear[e] = Vec3(b.sx[m], b.sy[m], b.sz[m]);
      note_overlap(stats, b.overlap[m], std::min(radius[i], radius[j]), i, j, -1);
    }
  };
  const int e_end = pruned_.begin(i_end);
  int touching = 0;
  for (int e0 = pruned_.begin(i_begin); e0 < e_end; e0 += kBlock) {
    const int e1 = std::min(e0 + kBlock, e_end);
    const TouchingSplit split =
        split_touching(e0, e1, owner, partner, radsum, x->data(), listed_e + listed, open_e);
    for (int q = 0; q < split.open; ++q) shear[open_e[q]].setZero();  // contact open
    if (to_entries) {
      for (int q = 0; q < split.open; ++q) entry_touching_[open_e[q]] = 0;
      for (int q = 0; q < split.touching; ++q) entry_touching_[listed_e[listed + q]] = 1;
    }
    listed += split.touching;
    touching += split.touching;
    if (listed >= kBlock) {
      gather_and_flush(kBlock);
      listed -= kBlock;
      std::copy(listed_e + kBlock, listed_e + kBlock + listed, listed_e);
    }
  }
  if (listed > 0) gather_and_flush(listed);
  stats.touching += touching;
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
  const std::vector<int>& grains = wall_list_.grains();
  const auto g_begin = std::lower_bound(grains.begin(), grains.end(), static_cast<int>(i_begin));
  const auto g_end = std::lower_bound(g_begin, grains.end(), static_cast<int>(i_end));
  for (auto g = g_begin; g != g_end; ++g) {
    const std::size_t i = static_cast<std::size_t>(*g);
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
    for (auto g = g_begin; g != g_end; ++g) {
      const std::size_t i = static_cast<std::size_t>(*g);
      p_.f[i] += f_wall_[i];
      p_.torque[i] += t_wall_[i];
    }
  }
}

}  // namespace vibro
