#pragma once
// The DEM step loop with LAMMPS `fix nve/sphere` semantics:
//   setup:  forces at t = 0 without updating contact history (as LAMMPS' run setup);
//   step:   half kick (v, omega), drift (x), t += dt, rebuild lists if any grain moved more
//           than half the skin (moving walls count), forces, half kick.
// Forces: grain-grain contacts, then wall contacts, then gravity, in that order (LAMMPS'
// pair-then-fixes order). Walls carried by bodies (the plate lid) follow the container walls in
// walls(): translated by their body's z, they act like any wall, and their reaction goes to the
// body.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "contact/hertz_history_batch.hpp"
#include "contact/material.hpp"
#include "engine/detail/force_part_kernels.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "engine/detail/ledger_kick_kernel.hpp"
#include "engine/detail/thread_team.hpp"
#include "geometry/wall.hpp"
#include "motion/drive.hpp"
#include "neighbor/pruned_pair_list.hpp"
#include "neighbor/verlet_list.hpp"
#include "neighbor/wall_list.hpp"
#include "state/checkpoint_state.hpp"
#include "state/energy_ledger.hpp"
#include "state/particle_state.hpp"

namespace vibro::inline engine {

struct SimulationSetup {
  ParticleState particles;
  std::vector<Wall> walls;
  Material material;
  Drive drive;
  Vec3 gravity{0.0, 0.0, -9.81};  // [m/s^2]
  double dt_s = 1e-5;
  double skin_m = 1e-3;
  // Pairs farther apart than this (beyond contact) are left out of the force loop until some
  // particle has moved half of it; exact (see neighbor/pruned_pair_list.hpp), only a speed knob.
  // 0: automatic, prune_margin_for(dt_s).
  double prune_margin_m = 0.0;
  bool track_energy = true;
  // A contact whose overlap exceeds this fraction of the smaller radius stops the run.
  double max_overlap_ratio = 0.5;
  // Rigid clumps whose members are entries of `particles` (see bodies/rigid_body.hpp).
  std::vector<std::shared_ptr<RigidBody>> bodies;
};

// The automatic prune margin: 50 um up to dt = 1e-5 s, then growing with dt (5 m/s x dt), so
// that the steps between prunes stay about as many at a larger step; measured at dt = 2.5e-5 s
// (fast mode): 125 um ran 5 % faster than 50 um, the extra candidates costing less than the
// prunes saved (bench/NOTES.md).
double prune_margin_for(double dt_s);

class Simulation {
 public:
  // Worst overlap found in a force pass (the run stops if it exceeds the limit).
  struct OverlapStats {
    int touching = 0;
    double worst_ratio = 0.0;
    int worst_i = -1, worst_j = -1;  // worst_j = -1 for a wall (worst_wall then)
    int worst_wall = -1;
    double power = 0.0;  // wall power of the pass [W]
  };
  // A threaded wall pass's terms of the global sums, in list order: the drive's power of each
  // touching contact, and each carried-wall contact's z force with its wall.
  struct WallTerms {
    std::vector<double> power;
    std::vector<int> reaction_wall;
    std::vector<double> reaction_z;
    void clear() { power.clear(), reaction_wall.clear(), reaction_z.clear(); }
  };
  // A range's cross entries that touch now (list order): partner, force on the owner, n x F_t,
  // overlap.
  struct CrossContacts {
    std::vector<int> partner;
    std::vector<Vec3> force, ncft;
    std::vector<double> overlap;
    void clear() { partner.clear(), force.clear(), ncft.clear(), overlap.clear(); }
  };
  explicit Simulation(SimulationSetup setup);

  void setup();  // forces at the current state, no history update
  void step();   // one time step
  void run(std::int64_t n);

  const ParticleState& particles() const { return p_; }
  ParticleState& mutable_particles() { return p_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const Material& material() const { return mat_; }
  const Drive& drive() const { return drive_; }
  double dt() const { return dt_; }
  std::int64_t step_count() const { return step_; }
  double time() const { return static_cast<double>(step_) * dt_; }
  double wall_shift() const { return drive_.displacement(time()); }
  double wall_velocity() const { return drive_.velocity_at(time(), dt_); }

  // Observables of the current state.
  double kinetic_energy_translational() const;
  double kinetic_energy_rotational() const;
  double gravitational_energy() const;  // -sum m g . x
  double elastic_energy() const;        // normal Hertz + tangential spring energy
  int contact_count() const { return pair_contacts_; }
  int wall_contact_count() const { return wall_contacts_; }
  double wall_power() const { return wall_power_; }  // sum F_wall . v_wall now [W]
  // sum_i F_i^wall . v_i over the free grains now [W]: the power of the wall contacts on the
  // grains, N times the seed's wall power per grain w_d (docs/model.md, "Wall power"). The
  // drive's input is wall_power() (F . v_wall); their difference is the power the wall contacts
  // store and dissipate.
  double wall_power_on_grains() const;
  const EnergyLedger& ledger() const { return ledger_; }
  double dissipated_energy() const { return ledger_.dissipated(elastic_energy()); }
  std::int64_t neighbor_builds() const { return pairs_.build_count(); }
  // Threads of the force loops (OpenMP). Results are bitwise identical for a fixed count; one
  // thread (the default) reproduces the LAMMPS-order sums exactly.
  void set_threads(int threads);
  int threads() const { return requested_threads_; }
  // Threads actually stepping now: with more than one requested the engine times both counts
  // now and then and steps with the faster (results do not depend on the count), so a loaded
  // machine falls back to one thread.
  int active_threads() const { return threads_; }
  // Steps this object has stepped with more than one thread (not checkpointed: a process value).
  std::int64_t multithreaded_steps() const { return multithreaded_steps_; }
  void set_adaptive_threads(bool on) { adaptive_threads_ = on; }
  // Fixes each thread's share of the work (one positive number per thread of the current
  // count, normalised here; by default the shares follow the threads' measured times).
  // Results do not depend on them: for tests and for timing a partition.
  void pin_range_shares(std::vector<double> shares);
  const std::vector<std::shared_ptr<RigidBody>>& bodies() const { return bodies_; }
  // Index of the body grain i belongs to, or -1 for a free grain.
  int body_of(std::size_t i) const { return body_of_[i]; }

  // The full state for a checkpoint, and its restoration into a Simulation built from the
  // same configuration (same grains, walls and bodies); continuing then gives the same bits
  // as a run that was never interrupted.
  CheckpointState save_checkpoint() const;
  void restore_checkpoint(const CheckpointState& state);

  // Moves the time origin (after a settling phase): the step counter restarts at 0.
  void reset_clock();
  void set_drive(const Drive& d) { drive_ = d; }

 private:
  void build_lists();
  void prune_pairs();
  bool needs_rebuild(double max_displacement_sq) const;
  // With the ledger on, the parts are summed into p_.f and p_.torque here only for the
  // particles the bodies read before the second kick (their members), unless `sum_free`
  // (setup): the ledger's kick sums the free grains' parts itself.
  void compute_forces(bool update_history, bool sum_free = true);
  void pair_forces(bool update_history);
  void pair_range(std::size_t i_begin, std::size_t i_end, bool update_history, ContactBlock& b,
                  OverlapStats& stats);
  // The pair pass over owners [i_begin, i_end). With kCross (threads), the entries whose
  // partner is at or beyond i_end were computed by cross_pair_pass() (`cross`, the touching
  // ones): only their owner side is added here, at their place in the list.
  template <bool kCross>
  void pair_range_impl(std::size_t i_begin, std::size_t i_end, bool update_history, ContactBlock& b,
                       OverlapStats& stats, const CrossContacts* cross);
  // Its body; kSplit: the sums go to two targets (PairTargets), else all to PairTargets::f.
  template <bool kCross, bool kSplit>
  void pair_range_sums(std::size_t i_begin, std::size_t i_end, bool update_history, ContactBlock& b,
                       OverlapStats& stats, const CrossContacts* cross);
  // Threads: the contacts of range r's cross entries (owner in r, partner in a later range),
  // with history update, to its dense cross list; then the partner sides that range r's
  // particles get from the cross entries of earlier ranges, in list order.
  void cross_pair_pass(int r, bool update_history, ContactBlock& b);
  void add_incoming_cross(int r);
  void wall_forces(bool update_history);
  void wall_range(std::size_t i_begin, std::size_t i_end, bool update_history, ContactBlock& b,
                  OverlapStats& stats, double* reaction_z, WallTerms* terms);
  void sum_forces(std::size_t i_begin, std::size_t i_end);
  // sum_forces() over the body members in [i_begin, i_end) only.
  void sum_member_forces(std::size_t i_begin, std::size_t i_end);
  // The same where the members are [kick_count_, n): their wall parts added to p_.f, p_.torque.
  void add_member_wall_parts(std::size_t i_begin, std::size_t i_end);
  // Where the pair pass sums particle i's forces and torques: f, t below `split`, f_high,
  // t_high from it (with the ledger on: the free grains' pair parts, the members' p_.f).
  struct PairTargets {
    Vec3 *f, *t, *f_high, *t_high;
    int split;
    Vec3& force(int i) const { return (i < split ? f : f_high)[i]; }
    Vec3& torque(int i) const { return (i < split ? t : t_high)[i]; }
  };
  PairTargets pair_targets();
  void zero_pair_targets(std::size_t i_begin, std::size_t i_end);  // of particles [i_begin, i_end)
  void check_pair_overlap(const OverlapStats& stats) const;
  void check_wall_overlap(const OverlapStats& stats) const;
  void update_wall_offsets();  // wall_shift_now_, wall_vz_now_ at the current state
  double wall_offset(std::size_t w) const;
  void precompute_kicks();
  // The kick factors from component c on (scalars when every kicked grain has the same).
  KickFactors kick_factors(std::size_t c) const;
  // First half kick and drift of the particles the kicks visit (v^n saved for the ledger);
  // returns false if a velocity or position became non-finite.
  bool kick_drift(std::size_t i_begin, std::size_t i_end, double& max_speed_sq);
  // Rebuilds or prunes the lists when the particles may have moved too far (exactly the
  // decisions of LAMMPS' per-step displacement test for the Verlet list). `kicked_disp_sq`,
  // if not negative, is the largest squared displacement since the build of the kicked
  // particles [0, kick_count_) (the threads form it over their ranges); the rest are measured
  // here.
  void update_lists(double max_speed_sq, double kicked_disp_sq = -1.0);
  // Largest |x_i - x_at_build_i|^2 over [i_begin, i_end), and at least `max_sq`.
  double max_displacement_sq(std::size_t i_begin, std::size_t i_end, double max_sq) const;
  double wall_displacement() const;  // of the walls since the last build [m]
  // With the ledger off (one thread) the force pass accumulates straight into p_.f and
  // p_.torque, and gravity is added by the next kick (here at setup).
  void add_gravity(std::size_t i_begin, std::size_t i_end);
  // Second half kick, with the ledger's products of [i_begin, i_end) added to `lanes` when the
  // ledger is on; false if a velocity became non-finite.
  bool kick_ledger(std::size_t i_begin, std::size_t i_end, LedgerLanes& lanes);
  // Second half kick (gravity first when forces are formed in place); false if non-finite.
  bool half_kick(std::size_t i_begin, std::size_t i_end);
  // The arrays of the ledger's kick (detail/ledger_kick_kernel.hpp).
  LedgerKickArrays ledger_kick_arrays();
  // The same kick, with the ledger's products stored (threads; summed in lanes later, as the
  // serial kick sums them).
  bool kick_ledger_terms(std::size_t i_begin, std::size_t i_end);
  // Adds a step's works to the ledger: the lanes' totals (pair, wall, gravity), the walls' and
  // the bodies' works.
  void add_ledger_works(const LedgerLanes& lanes);
  void save_body_ledger_state();
  void begin_ledger_step();  // the ledger's previous-step parts, before a step
  void check_finite() const;
  void step_threaded();
  // Range r's part of the threaded force pass: walls, then pairs, summed into p_.f, p_.torque
  // (forming forces in place: pairs, then walls); returns the seconds spent waiting for earlier
  // ranges' cross entries.
  double forces_threaded(int r, bool update_history);
  void finish_forces_threaded();
  // The ranges' cuts from their measured speeds, and their cross entries (after a pruning).
  void set_range_cuts();
  // Without the ledger: forces accumulate straight into p_.f / p_.torque (each thread into its
  // range's), walls after pairs, gravity in the kick.
  bool direct_forces() const { return !track_energy_; }

  ParticleState p_;
  std::vector<Wall> walls_;
  std::vector<std::shared_ptr<RigidBody>> bodies_;
  std::vector<int> body_of_;      // -1: free grain
  std::vector<int> members_;      // every body member, increasing
  std::vector<int> member_slot_;  // per particle: its index in its body's members(), or -1
  std::vector<char> body_gives_member_state_;  // per body: RigidBody::member_state() works
  std::size_t kick_count_ = 0;                 // the kicks visit [0, kick_count_) (all free grains)
  std::vector<double> contact_mass_;           // m used in m*: the grain's, or its body's
  std::vector<double> gravity_mass_;  // m for free grains, 0 for members (bodies apply theirs)
  std::vector<int> wall_body_;        // body carrying wall w, or -1 (container walls)
  std::vector<double> wall_shift_now_, wall_vz_now_;  // per wall, for the current force pass
  std::vector<double> wall_reaction_;  // per thread x wall: z force of the grains on the wall
  Material mat_;
  Material mat_normal_only_;  // for walls with tangential = false
  Drive drive_;
  Vec3 gravity_;
  double dt_;
  double skin_;
  double prune_margin_;
  bool track_energy_;
  double max_overlap_ratio_;

  std::int64_t step_ = 0;
  VerletList pairs_;
  PrunedPairList pruned_;
  WallList wall_list_;
  std::vector<Vec3> x_at_build_;
  double moved_since_build_ = 0.0, moved_since_prune_ = 0.0;  // bounds on displacements [m]
  // The bound has ruled out no rebuild since the last build, so the exact test runs every step
  // until the next one (the threads then form the kicked particles' part of it in their ranges).
  bool exact_test_due_ = false;
  double shift_at_build_ = 0.0;
  bool setup_done_ = false;
  bool pruned_valid_ = false;
  int wall_zero_pending_ = 2;  // force passes that must clear the whole wall-force arrays

  std::unique_ptr<ContactBlock> block_;  // scratch for the vectorised contact law
  int threads_ = 1;                      // stepping now
  int requested_threads_ = 1;            // set_threads()
  bool adaptive_threads_ = true;
  // Timing of the thread counts (choose_threads): steps left in the current probe window, its
  // start, and the seconds per step measured with the requested count in the first timed
  // window and with one thread.
  std::int64_t probe_left_ = 0, next_probe_step_ = 0;
  int probe_phase_ = 0;
  double probe_start_s_ = 0.0, threaded_s_per_step_ = 0.0, single_s_per_step_ = 0.0;
  std::int64_t multithreaded_steps_ = 0;
  void activate_threads(int threads);
  void choose_threads();
  std::unique_ptr<ThreadTeam> team_;
  std::vector<std::unique_ptr<ContactBlock>> thread_blocks_;
  // Per thread (padded against false sharing): statistics and partial results of a pass.
  struct alignas(64) ThreadPart {
    OverlapStats pairs, walls;
    WallTerms wall_terms;
    CrossContacts cross;
    double max_speed_sq = 0.0;
    double max_disp_sq = -1.0;  // of the range's kicked particles since the build; -1: not formed
    double busy_s = 0.0;        // force pass and kick since the cuts were last set, waits excluded
    std::int64_t busy_steps = 0;
    bool finite = true;
  };
  std::vector<ThreadPart> parts_;  // per range
  // Threads own contiguous particle ranges [range_cut_[r], range_cut_[r+1]) for every pass
  // (kicks, drift, walls, pairs by owner, force sums), so a particle's data stays in one core's
  // cache; only the pairs across a cut and the serial section move data between cores. Range r
  // has the fraction range_share_[r] of the estimated work, adjusted by the measured times.
  std::vector<int> range_cut_;
  std::vector<double> range_share_;
  bool shares_pinned_ = false;
  std::vector<std::vector<int>> cross_entries_;  // per range: entries with the partner beyond it
  // Per range: the halo, the distinct partners of its cross entries, whose state (x, v, omega)
  // its thread copies in one loop of independent loads before the cross pass (reading them
  // entry by entry from another core's cache costs several times more), and each cross entry's
  // slot in it.
  std::vector<std::vector<int>> halo_particle_, cross_halo_slot_;
  // Per range and halo slot: the body whose member_state() gives the partner's state (members
  // of such a body are read from their body, whose few numbers the main thread updates, rather
  // than from particle arrays it has just written), or -1.
  std::vector<std::vector<int>> halo_body_;
  std::vector<std::vector<double>> halo_state_;  // per range: 9 doubles a slot
  std::vector<double> ledger_products_;          // per component x 3 (pair, wall, gravity), threads
  std::vector<double> ledger_free3_;             // per component: 1 free, 0 member; empty: all free
  // dt/(2m), dt/(2 * 0.4 m r^2) and m g, per component of the Vec3 arrays.
  std::vector<double> kick_v3_, kick_w3_, gravity3_;
  bool kick_uniform_ = false;
  bool gravity_uniform_ = false;  // every kicked grain has the same m g (precompute_kicks)
  // Per-grain force parts (the ledger needs them separately) and the previous step's (swapped,
  // not copied).
  std::vector<Vec3> f_pair_, t_pair_, f_wall_, t_wall_;
  std::vector<Vec3> f_pair_prev_, t_pair_prev_, f_wall_prev_, t_wall_prev_;
  // f_pair_, t_pair_ (pair_clear_) and f_pair_prev_, t_pair_prev_ (pair_prev_clear_) hold +0
  // over the free grains [0, kick_count_): the ledger's kick clears the previous parts after
  // reading them and the swap hands that buffer to the next pair pass, which skips clearing it.
  bool pair_clear_ = false, pair_prev_clear_ = false;
  double wall_power_prev_ = 0.0;
  struct BodyLedgerState {
    double velocity, load, external_power;
  };
  std::vector<BodyLedgerState> body_prev_;
  double wall_power_ = 0.0;
  int pair_contacts_ = 0;
  int wall_contacts_ = 0;
  EnergyLedger ledger_;
};

}  // namespace vibro::engine
