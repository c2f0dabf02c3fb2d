#pragma once
// What a DEM run measures: every scalar series of /observables at the observing cadence, the
// time averages over the measuring window and the summary physics built on them (K, Kbar,
// <Omega>, eta, the lid's height and load; docs/rheometer.md, "Observables"). It reads the
// simulation and writes through an ObservableSink; files are the run loop's business.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bodies/axis_rotor.hpp"
#include "bodies/lid.hpp"
#include "config/dem_config.hpp"
#include "engine/simulation.hpp"
#include "io/h5md_writer.hpp"
#include "observe/run_sanity.hpp"
#include "observe/time_average.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro::observe {

// Where the series go (the H5MD file, or the spool of a checkpointed run).
class ObservableSink {
 public:
  virtual ~ObservableSink() = default;
  virtual void observable(const std::string& name, std::int64_t step, double t_s, double value) = 0;
};

class RunObservables {
 public:
  // The averages, in the fixed order a checkpoint stores their samples in.
  static constexpr std::size_t kAverages = 8;

  // The averaged quantities summed over every step since the last sample (a checkpoint carries
  // them: checkpoints need not fall on a sampling step).
  struct IntervalSums {
    std::array<double, kAverages> sum{};
    std::int64_t steps = 0;
  };

  RunObservables(const config::DemConfig& config, const scenes::Scene& scene);

  // After every step: the averaged quantities' values (K, K in the container frame, the walls'
  // powers, the contact count, the vane's rate, the lid's height and load) are added to the
  // interval's sums. A sampled series sees a periodic drive at the phases of its sampling steps
  // only (sampled every 1 ms, a 1000 Hz drive is seen at one phase: K 34 % low, <Omega> 17 % low
  // in a rheometer run), so the averages are of the interval means, every step counted: the
  // seed's time integrals (docs/statistics.md, "Interval means").
  void accumulate_step();
  // One sample of every series at the simulation's current step (sanity checks first), and of
  // each averaged quantity its mean over the interval since the last sample (series
  // NAME_interval_mean; at step 0, its value then); the averages take the interval means of the
  // intervals inside the measuring window.
  void sample(ObservableSink& out);
  // The bodies' coordinates written beside a full snapshot (vane angle and rate in degrees).
  std::vector<io::SnapshotScalar> snapshot_scalars() const;

  // For checkpoints: the accumulators' samples and the largest ledger residual so far.
  std::vector<std::vector<double>> accumulator_samples() const;
  double max_ledger_residual() const { return max_ledger_residual_; }
  // The lid's contact force over the transient so far (its sum and sample count), which the
  // check at t0 (check_lid_load) averages: a checkpoint carries it, so that a resumed run's
  // check sees the whole transient, not only its own part of it.
  struct LidLoad {
    double force_sum_n = 0.0;
    std::uint64_t samples = 0;
  };
  LidLoad lid_load() const { return {lid_force_sum_, lid_force_samples_}; }
  // From a checkpoint; InputError naming `ckpt_path` if the count of accumulators differs or a
  // value is not finite or out of range.
  void restore(const std::vector<std::vector<double>>& samples, double max_ledger_residual,
               const std::string& ckpt_path, const LidLoad& lid_load, const IntervalSums& interval);
  const IntervalSums& interval_sums() const { return interval_; }

  // With time.adaptive the averages take every sample from t = 0 (the window's start is known
  // only when the run stops): the series of the rule's target `quantity` ("K": the granular
  // temperature, lab frame; "omega": the vane's rate, deg/s) so far, the values of its
  // /observables series (granular_temperature_interval_mean, vane_omega_interval_mean). A
  // checkpoint carries them.
  std::span<const double> adaptive_series(const std::string& quantity) const;
  // At the adaptive run's end: the averages keep the samples from `first_sample` (the detected
  // t0) on, and the lid's load over the transient before it is checked (check_lid_load).
  void start_window_at(std::size_t first_sample);

  // The summary physics over the window into `v` (a value without enough samples is NaN and is
  // dropped by the caller).
  void add_summary(std::map<std::string, double>& v) const;

  double grain_count() const { return n_; }

 private:
  void sample_energy_terms(ObservableSink& out, std::int64_t s, double t);
  // The averaged quantities now, in the order of kAverages (K and K_container from one pass).
  std::array<double, kAverages> averaged_values_now() const;
  // The series NAME_interval_mean at this sample, the averages fed, the interval reset.
  void sample_interval_means(ObservableSink& out, std::int64_t s, double t);

  const config::DemConfig& config_;
  const Simulation& sim_;
  std::shared_ptr<AxisRotor> vane_;
  std::shared_ptr<Lid> lid_;
  // Grains are the particles that belong to no body (vane and lid members are not grains).
  std::vector<std::size_t> grains_;
  double n_ = 0.0;
  // Averages run over the measurement window [t0, t0 + T] for the rheometer, else the whole run
  // (and with time.adaptive from t = 0 until start_window_at).
  bool adaptive_ = false;
  double t_measure_start_s_ = 0.0;
  SanityLimits sanity_;
  // The vane's tip radius (its outermost member's distance from the axis plus its radius) [m].
  double vane_tip_radius_m_ = 0.0;
  // The lid's contact force summed over the transient's samples (a resumed run: from the
  // checkpoint on, those before it included), and whether the window's start was checked
  // (check_lid_load) already.
  double lid_force_sum_ = 0.0;
  std::uint64_t lid_force_samples_ = 0;
  bool lid_load_checked_ = false;
  std::array<TimeAverage, kAverages> averages_;
  IntervalSums interval_;
  double grain_mass_kg_ = 0.0;      // of all grains (K_container from sum m v_z)
  bool grains_contiguous_ = false;  // grains_ is one block of indices (the flat kernel's case)
  double max_ledger_residual_ = 0.0;
};

}  // namespace vibro::observe
