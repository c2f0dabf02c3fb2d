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
#include "engine/detail/force_part_kernels.hpp"
#include "engine/simulation.hpp"
#include "neighbor/touching_pairs.hpp"

namespace vibro::inline engine {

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

void Simulation::compute_forces(bool update_history, bool sum_free) {
  // Pair and wall parts are kept apart when the ledger needs them, and summed in one fixed
  // order, (pair + wall) + gravity; without the ledger the same sums are formed in place (the
  // wall part is one per-grain sum added to the pair part) and the kick adds gravity, so a
  // run's bits do not depend on whether the ledger is on. Members after the free grains get
  // their pair parts in place even with the ledger (pair_targets()).
  pair_forces(update_history);
  wall_forces(update_history);
  if (direct_forces()) return;
  if (sum_free) sum_forces(0, kick_count_);
  sum_member_forces(0, p_.size());
}

void Simulation::sum_member_forces(std::size_t i_begin, std::size_t i_end) {
  // The bodies read their members' sums before the ledger's kick; the free grains' sums are
  // formed by that kick, which first reads their force of the step before (it reconstructs
  // the step's first velocity from it), so they must not be overwritten here.
  if (kick_count_ + members_.size() == p_.size()) {
    add_member_wall_parts(std::max(i_begin, kick_count_), std::max(i_end, kick_count_));
    return;
  }
  const auto first = std::lower_bound(members_.begin(), members_.end(), static_cast<int>(i_begin));
  for (auto m = first; m != members_.end() && *m < static_cast<int>(i_end); ++m) {
    sum_forces(static_cast<std::size_t>(*m), static_cast<std::size_t>(*m) + 1);
  }
}

void Simulation::add_member_wall_parts(std::size_t i_begin, std::size_t i_end) {
  // The members after the free grains have their pair parts in p_.f and p_.torque already
  // (pair_targets()); sum_forces()' (pair + wall) + m g is that plus the wall part, bit for
  // bit: m g is +-0 for a member (bodies apply their own gravity), the wall part +0 off the
  // wall list (cleared at a list build, never written after), a part summed from +0 is never
  // -0, and x + (+-0) == x for every other x.
  const std::vector<int>& grains = wall_list_.grains();
  const auto g_begin = std::lower_bound(grains.begin(), grains.end(), static_cast<int>(i_begin));
  for (auto g = g_begin; g != grains.end() && *g < static_cast<int>(i_end); ++g) {
    const std::size_t i = static_cast<std::size_t>(*g);
    p_.f[i] += f_wall_[i];
    p_.torque[i] += t_wall_[i];
  }
}

Simulation::PairTargets Simulation::pair_targets() {
  if (direct_forces()) {
    return PairTargets{p_.f.data(), p_.torque.data(), p_.f.data(), p_.torque.data(),
                       static_cast<int>(p_.size())};
  }
  // Members after the free grains (kick_count_ < n only then): the ledger does not need their
  // pair parts apart, and summed straight into p_.f they need no pass to copy them there.
  return PairTargets{f_pair_.data(), t_pair_.data(), p_.f.data(), p_.torque.data(),
                     static_cast<int>(kick_count_)};
}

void Simulation::zero_pair_targets(std::size_t i_begin, std::size_t i_end) {
  // Below the split the ledger's kick may have cleared them already (pair_clear_).
  const PairTargets pt = pair_targets();
  const std::size_t split = std::clamp(static_cast<std::size_t>(pt.split), i_begin, i_end);
  const std::size_t low = pair_clear_ ? 0 : (split - i_begin) * sizeof(Vec3);
  const std::size_t high = (i_end - split) * sizeof(Vec3);
  std::memset(static_cast<void*>(pt.f + i_begin), 0, low);
  std::memset(static_cast<void*>(pt.t + i_begin), 0, low);
  std::memset(static_cast<void*>(pt.f_high + split), 0, high);
  std::memset(static_cast<void*>(pt.t_high + split), 0, high);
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
  zero_pair_targets(0, p_.size());
  pair_range(0, p_.size(), update_history, *block_, stats);
  pair_clear_ = false;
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
  pair_range_impl<false>(i_begin, i_end, update_history, b, stats, nullptr);
}

namespace {

// One pruned entry's contact-law inputs into lane q of the block (owner i, partner j).
inline void pack_pair(ContactBlock& b, int q, int e, const Vec3& xi, const Vec3& vi, const Vec3& wi,
                      double ri, const Vec3& xj, const Vec3& vj, const Vec3& wj, double rj,
                      const Vec3* shear, const double* radsum, const double* reff,
                      const double* meff) {
  const Vec3 del = xi - xj;
  const Vec3 vr = vi - vj;
  const Vec3 ws = ri * wi + rj * wj;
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

}  // namespace

template <bool kCross, bool kSplit>
void Simulation::pair_range_sums(std::size_t i_begin, std::size_t i_end, bool update_history,
                                 ContactBlock& b, OverlapStats& stats, const CrossContacts* cross) {
  // pair_range_impl() says how.
  constexpr int kBlock = static_cast<int>(ContactBlock::kSize);
  const PairTargets pt = pair_targets();
  Vec3* __restrict f = pt.f;
  Vec3* __restrict t = pt.t;
  auto force = [&](int i) -> Vec3& { return kSplit ? pt.force(i) : f[i]; };
  auto torque = [&](int i) -> Vec3& { return kSplit ? pt.torque(i) : t[i]; };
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
  const int cross_from = static_cast<int>(i_end);
  std::size_t next_cross = 0;  // the touching cross entries come in list order
  auto gather_and_flush = [&](int n) {
    int lanes = 0;
    for (int q = 0; q < n; ++q) {
      const int e = listed_e[q];
      if (kCross && partner[e] >= cross_from) continue;
      const int i = owner[e], j = partner[e];
      pack_pair(b, lanes++, e, x[i], v[i], w[i], radius[i], x[j], v[j], w[j], radius[j], shear,
                radsum, reff, meff);
    }
    if (lanes > 0) {
      hertz_history_block(mat_, dt_, update_history, static_cast<std::size_t>(lanes), b);
    }
    int m = 0;
    for (int q = 0; q < n; ++q) {
      const int e = listed_e[q];
      const int i = owner[e], j = partner[e];
      if (kCross && j >= cross_from) {
        const std::size_t c = next_cross++;
        force(i) += cross->force[c];
        torque(i) -= radius[i] * cross->ncft[c];
        note_overlap(stats, cross->overlap[c], std::min(radius[i], radius[j]), i, j, -1);
        continue;
      }
      const Vec3 fij(b.fx[m], b.fy[m], b.fz[m]);
      const Vec3 g(b.gx[m], b.gy[m], b.gz[m]);
      force(i) += fij;
      force(j) -= fij;
      torque(i) -= radius[i] * g;
      torque(j) -= radius[j] * g;
      shear[e] = Vec3(b.sx[m], b.sy[m], b.sz[m]);
      note_overlap(stats, b.overlap[m], std::min(radius[i], radius[j]), i, j, -1);
      ++m;
    }
  };
  const int e_end = pruned_.begin(i_end);
  int touching = 0;
  for (int e0 = pruned_.begin(i_begin); e0 < e_end; e0 += kBlock) {
    const int e1 = std::min(e0 + kBlock, e_end);
    const TouchingSplit split =
        split_touching(e0, e1, owner, partner, radsum, x->data(), listed_e + listed, open_e);
    for (int q = 0; q < split.open; ++q) shear[open_e[q]].setZero();  // contact open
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

template <bool kCross>
void Simulation::pair_range_impl(std::size_t i_begin, std::size_t i_end, bool update_history,
                                 ContactBlock& b, OverlapStats& stats, const CrossContacts* cross) {
  // The candidates are tested in chunks (split_touching: branch-free), the touching ones are
  // gathered into blocks of arrays, the contact law runs vectorised over a block, and the
  // forces are scattered back in list order: the same sums in the same order as a
  // contact-by-contact loop, so the results are identical. A pair that does not touch gets its
  // history zeroed. Cross entries (kCross) skip the law: their force, computed once by
  // cross_pair_pass(), is added to the owner at its place in the order.
  // Two targets only where the ledger splits them: a select per sum cost the ledger-off run
  // about 1 % (farm-bench).
  if (pair_targets().split < static_cast<int>(p_.size())) {
    pair_range_sums<kCross, true>(i_begin, i_end, update_history, b, stats, cross);
  } else {
    pair_range_sums<kCross, false>(i_begin, i_end, update_history, b, stats, cross);
  }
}

template void Simulation::pair_range_impl<false>(std::size_t, std::size_t, bool, ContactBlock&,
                                                 OverlapStats&, const CrossContacts*);
template void Simulation::pair_range_impl<true>(std::size_t, std::size_t, bool, ContactBlock&,
                                                OverlapStats&, const CrossContacts*);

void Simulation::cross_pair_pass(int r, bool update_history, ContactBlock& b) {
  // The same touching test and contact law as the main pass (a lane's result does not depend
  // on its place in a block), on copies of the partners' state, so these forces are the ones a
  // serial pass forms. The results are stored densely: they cross to the partner's thread.
  constexpr int kBlock = static_cast<int>(ContactBlock::kSize);
  const std::vector<int>& entries = cross_entries_[static_cast<std::size_t>(r)];
  const std::vector<int>& slots = cross_halo_slot_[static_cast<std::size_t>(r)];
  CrossContacts& out = parts_[static_cast<std::size_t>(r)].cross;
  out.clear();
  const double* radius = p_.radius.data();
  const int* owner = pruned_.owners();
  const int* partner = pruned_.partners();
  const double* radsum = pruned_.radsums();
  Vec3* shear = pruned_.shear_data();
  {
    const std::vector<int>& halo_particle = halo_particle_[static_cast<std::size_t>(r)];
    const std::vector<int>& halo_body = halo_body_[static_cast<std::size_t>(r)];
    double* h = halo_state_[static_cast<std::size_t>(r)].data();
    for (std::size_t s = 0; s < halo_particle.size(); ++s) {
      const int j = halo_particle[s];
      Vec3 xj, vj, wj;
      if (halo_body[s] >= 0) {
        bodies_[static_cast<std::size_t>(halo_body[s])]->member_state(
            static_cast<std::size_t>(member_slot_[static_cast<std::size_t>(j)]), xj, vj, wj);
      } else {
        xj = p_.x[j], vj = p_.v[j], wj = p_.omega[j];
      }
      h[0] = xj.x(), h[1] = xj.y(), h[2] = xj.z();
      h[3] = vj.x(), h[4] = vj.y(), h[5] = vj.z();
      h[6] = wj.x(), h[7] = wj.y(), h[8] = wj.z();
      h += 9;
    }
  }
  const double* halo = halo_state_[static_cast<std::size_t>(r)].data();
  int touching_q[kBlock], open_q[kBlock];
  double partner_x[3 * kBlock];
  for (std::size_t c0 = 0; c0 < entries.size(); c0 += kBlock) {
    const int count = static_cast<int>(std::min<std::size_t>(kBlock, entries.size() - c0));
    for (int q = 0; q < count; ++q) {
      const double* h = halo + 9 * slots[c0 + static_cast<std::size_t>(q)];
      partner_x[3 * q] = h[0], partner_x[3 * q + 1] = h[1], partner_x[3 * q + 2] = h[2];
    }
    const TouchingSplit split =
        split_touching_listed(entries.data() + c0, count, owner, radsum, p_.x.data()->data(),
                              partner_x, 3, touching_q, open_q);
    for (int q = 0; q < split.open; ++q)
      shear[entries[c0 + static_cast<std::size_t>(open_q[q])]].setZero();
    if (split.touching == 0) continue;
    for (int m = 0; m < split.touching; ++m) {
      const std::size_t c = c0 + static_cast<std::size_t>(touching_q[m]);
      const int e = entries[c], i = owner[e], j = partner[e];
      const double* h = halo + 9 * slots[c];
      pack_pair(b, m, e, p_.x[i], p_.v[i], p_.omega[i], radius[i], Vec3(h[0], h[1], h[2]),
                Vec3(h[3], h[4], h[5]), Vec3(h[6], h[7], h[8]), radius[j], shear, radsum,
                pruned_.reffs(), pruned_.meffs());
    }
    hertz_history_block(mat_, dt_, update_history, static_cast<std::size_t>(split.touching), b);
    for (int m = 0; m < split.touching; ++m) {
      const int e = entries[c0 + static_cast<std::size_t>(touching_q[m])];
      out.partner.push_back(partner[e]);
      out.force.emplace_back(b.fx[m], b.fy[m], b.fz[m]);
      out.ncft.emplace_back(b.gx[m], b.gy[m], b.gz[m]);
      out.overlap.push_back(b.overlap[m]);
      shear[e] = Vec3(b.sx[m], b.sy[m], b.sz[m]);
    }
  }
}

void Simulation::add_incoming_cross(int r) {
  // A particle's first contributions in list order are those of owners before its range (by
  // owner, as the earlier ranges' cross contacts are listed), as -F and -r (n x F_t).
  const int lo = range_cut_[static_cast<std::size_t>(r)];
  const int hi = range_cut_[static_cast<std::size_t>(r) + 1];
  const PairTargets pt = pair_targets();
  for (int q = 0; q < r; ++q) {
    const CrossContacts& in = parts_[static_cast<std::size_t>(q)].cross;
    for (std::size_t c = 0; c < in.partner.size(); ++c) {
      const int j = in.partner[c];
      if (j < lo || j >= hi) continue;
      pt.force(j) -= in.force[c];
      pt.torque(j) -= p_.radius[j] * in.ncft[c];
    }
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
  wall_range(0, p_.size(), update_history, *block_, stats, wall_reaction_.data(), nullptr);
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
                            WallTerms* terms) {
  // With `terms` (threads) the drive's power and the carried walls' reactions are listed per
  // touching contact and summed in list order later.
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
        if (terms) {
          terms->power.push_back(power);
        } else {
          stats.power += power;
        }
      } else {
        // A carried wall is a degree of freedom, not an input: its work is the body's
        // contact load in the ledger. Only z matters (the body moves along z only).
        if (terms) {
          terms->reaction_wall.push_back(wi);
          terms->reaction_z.push_back(force.z());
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

}  // namespace vibro::engine
