#pragma once
// The pairs of a Verlet list that can touch before the next pruning: those closer than
// r_i + r_j + margin when pruned. While no particle has moved more than margin / 2 since, a pair
// left out cannot touch (its gap shrinks by at most margin), so the force loop visits only these
// entries and gets exactly the contacts, in the same order, as a loop over the whole list; the
// Verlet list keeps its larger skin so that it is rebuilt rarely.
//
// The history of a dropped pair is zeroed when it is dropped: it is not touching then, which is
// what a loop over the whole list would have found (and zeroed) at this step.
//
// The list also keeps, for each particle j, the entries whose partner is j, in increasing order
// of their owner i: the order in which a serial loop over the list adds -F to j. A per-particle
// pass over these gives the serial sums without scattering (threads use it).
#include <vector>

#include "core/vec3.hpp"
#include "neighbor/verlet_list.hpp"

namespace vibro::inline neighbor {

class PrunedPairList {
 public:
  // Keeps the entries of `list` with |x_i - x_j| < r_i + r_j + margin_m; zeroes the history of
  // the others.
  // `contact_mass` is the m of each particle in m* (its body's mass for a clump member).
  // The kept entries' history moves into this list (shear(m), dense in entry order, which the
  // force loop reads and writes), until release_history() or the next prune() puts it back.
  void prune(VerletList& list, const std::vector<Vec3>& x, const std::vector<double>& radius,
             const std::vector<double>& contact_mass, double margin_m);
  // Writes the entries' history back into the Verlet list they were pruned from (before it is
  // rebuilt); the list then holds all of it again.
  void release_history(VerletList& list);
  // Forgets the history without writing it back (the Verlet list was replaced wholesale).
  void discard_history() { holds_history_ = false; }
  // A copy of the Verlet list's history with this list's entries' current history in place.
  std::vector<Vec3> merged_history(const VerletList& list) const;
  Vec3& shear(int m) { return shear_[m]; }
  const Vec3& shear(int m) const { return shear_[m]; }
  Vec3* shear_data() { return shear_.data(); }

  std::size_t size() const { return slot_.size(); }
  int begin(std::size_t i) const { return offsets_[i]; }
  int end(std::size_t i) const { return offsets_[i + 1]; }
  int partner(int m) const { return partner_[m]; }
  int slot(int m) const { return slot_[m]; }  // the entry's index in the Verlet list
  // Per-pair constants of the contact law, computed once per pruning with the law's formulas.
  double radsum(int m) const { return radsum_[m]; }  // r_i + r_j [m]
  double reff(int m) const { return reff_[m]; }      // R* = r_i r_j / (r_i + r_j) [m]
  double meff(int m) const { return meff_[m]; }      // m* = m_i m_j / (m_i + m_j) [kg]

  // Raw arrays for the force loop (indexed by entry).
  const int* owners() const { return owner_.data(); }  // per entry: its i (sorted)
  const int* partners() const { return partner_.data(); }
  const double* radsums() const { return radsum_.data(); }
  const double* reffs() const { return reff_.data(); }
  const double* meffs() const { return meff_.data(); }

 private:
  std::vector<int> offsets_{0};
  std::vector<int> owner_, partner_, slot_;
  std::vector<double> radsum_, reff_, meff_;
  std::vector<int> dropped_;  // scratch of prune()
  std::vector<Vec3> shear_;
  bool holds_history_ = false;
};

}  // namespace vibro::neighbor
