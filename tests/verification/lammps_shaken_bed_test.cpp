// vibro against LAMMPS on the 500-grain shaken bed (reference/lammps/shaken_bed_500 and
// energy_shaken_bed): trajectory agreement while round-off has not grown, then statistics within
// the run-to-run spread LAMMPS itself shows, and the energy balance.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include "lammps_reference.hpp"
#include "two_sample.hpp"

namespace vibro::testing {
namespace {

const std::string kRoot = VIBRO_SOURCE_DIR;
const std::string kBed = kRoot + "/reference/lammps/shaken_bed_500";

TEST(LammpsShakenBed, TrajectoryAgreesForFirst2000Steps) {
  const config::DemConfig cfg =
      config::load_dem_config(kRoot + "/reference/lammps/vibro_configs/shaken_bed_500.yaml");
  auto sim = scenes::build_scene(cfg);
  const auto rows = read_reference_trajectory(kBed + "/trajectory_all.csv");
  std::map<std::int64_t, std::size_t> index_of;
  const ParticleState& p = sim->particles();
  for (std::size_t i = 0; i < p.size(); ++i) index_of[p.id[i]] = i;
  double max_dx = 0.0, max_dv = 0.0;
  for (const auto& r : rows) {
    while (sim->step_count() < r.step) sim->step();
    const std::size_t i = index_of.at(r.id);
    for (int d = 0; d < 3; ++d) {
      max_dx = std::max(max_dx, std::fabs(p.x[i][d] - r.q[d]));
      max_dv = std::max(max_dv, std::fabs(p.v[i][d] - r.q[3 + d]));
    }
  }
  std::cout << "shaken_bed_500, steps 0-2000: max |dx| = " << max_dx << " m, max |dv| = " << max_dv
            << " m/s over " << rows.size() << " rows\n";
  // LAMMPS against itself with a 1e-15 m/s perturbation drifts 8.8e-15 m by step 2000, and
  // with 1e-9 m/s by 2.5e-10 m (divergence.csv). Round-off-level agreement means staying far
  // below the latter: 1e-12 m leaves room for ~100x the round-off growth LAMMPS shows.
  EXPECT_LT(max_dx, 1e-12);
  EXPECT_LT(max_dv, 1e-9);  // velocities ~0.1 m/s; same margin in relative terms
}

// Window means (0.2 s to 1.0 s, every 100 steps) of one vibro run whose initial velocities are
// perturbed by `perturb` * U(-1, 1) m/s per component (as the LAMMPS repeats were).
std::array<double, 4> vibro_window_means(double perturb, unsigned seed) {
  const config::DemConfig cfg =
      config::load_dem_config(kRoot + "/reference/lammps/vibro_configs/shaken_bed_500.yaml");
  auto sim = scenes::build_scene(cfg);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : sim->mutable_particles().v) {
    for (int d = 0; d < 3; ++d) v[d] += perturb * u(rng);
  }
  sim->setup();
  const double n = static_cast<double>(sim->particles().size());
  std::array<double, 4> sum{};
  int samples = 0;
  while (sim->step_count() < 100000) {
    sim->step();
    if (sim->step_count() >= 20000 && sim->step_count() % 100 == 0) {
      sum[0] += sim->kinetic_energy_translational() / n;
      sum[1] += sim->kinetic_energy_rotational() / n;
      sum[2] += sim->contact_count();
      sum[3] += sim->wall_contact_count();
      ++samples;
    }
  }
  for (double& x : sum) x /= samples;
  return sum;
}

TEST(LammpsShakenBed, StatisticsAgreeWithinRunToRunSpread) {
  // Five vibro runs (one unperturbed, four perturbed by 1e-9 m/s) against LAMMPS' five: the
  // same ensemble of chaotic trajectories, compared by a two-sample test.
  const YAML::Node spread = YAML::LoadFile(kBed + "/summary.yaml")["spread"];
  const char* keys[4] = {"ke_trans_per_grain", "ke_rot_per_grain", "n_contacts_pair", "walls"};
  std::vector<std::vector<double>> vibro(4), lammps(4);
  for (unsigned s = 0; s < 5; ++s) {
    const auto m = vibro_window_means(s == 0 ? 0.0 : 1e-9, s);
    for (int q = 0; q < 4; ++q) vibro[q].push_back(m[q]);
  }
  for (int q = 0; q < 3; ++q) {
    for (const auto& kv : spread[keys[q]]["window_mean_per_run"]) {
      lammps[q].push_back(kv.second.as<double>());
    }
  }
  // Wall contacts: LAMMPS counts floor and side separately; vibro counts both.
  const auto floor = spread["n_contacts_floor"]["window_mean_per_run"];
  const auto side = spread["n_contacts_side"]["window_mean_per_run"];
  for (const auto& kv : floor) {
    lammps[3].push_back(kv.second.as<double>() + side[kv.first.as<std::string>()].as<double>());
  }
  for (int q = 0; q < 4; ++q) {
    const double diff = sample_mean(vibro[q]) - sample_mean(lammps[q]);
    const double se = pooled_standard_error(vibro[q], lammps[q]);
    std::cout << keys[q] << ": vibro " << sample_mean(vibro[q]) << " +- "
              << std::sqrt(sample_variance(vibro[q])) << " (std of 5 runs), LAMMPS "
              << sample_mean(lammps[q]) << " +- " << std::sqrt(sample_variance(lammps[q]))
              << "; difference " << diff / se << " standard errors\n";
    // Student t with 8 degrees of freedom: |t| < 3.5 holds with probability 99.2 % when both
    // codes sample the same distribution.
    EXPECT_LT(std::fabs(diff), 3.5 * se) << keys[q];
  }
}

TEST(LammpsShakenBed, EnergyBalanceClosesAndMatchesLammps) {
  const config::DemConfig cfg =
      config::load_dem_config(kRoot + "/reference/lammps/vibro_configs/energy_shaken_bed.yaml");
  auto sim = scenes::build_scene(cfg);
  const double ke0 = sim->kinetic_energy_translational() + sim->kinetic_energy_rotational();
  const double pe0 = sim->gravitational_energy();
  sim->run(cfg.steps);
  const EnergyLedger& L = sim->ledger();
  const double ke = sim->kinetic_energy_translational() + sim->kinetic_energy_rotational();
  // Exact discrete identity of velocity Verlet: round-off only (1e-12 of the works' size).
  const double works =
      std::fabs(L.work_gravity) + std::fabs(L.work_pair) + std::fabs(L.work_wall_contact);
  EXPECT_NEAR(ke - ke0, L.work_gravity + L.work_pair + L.work_wall_contact, 1e-12 * works);

  // LAMMPS' last row: W_walls and dissipation = W - d(KE + PE + E_el) at t = 0.2 s.
  std::ifstream in(kBed + "/../energy_shaken_bed/energy.csv");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<double> v;
  std::stringstream ss(last);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
  const double lammps_w = v[4], lammps_d = v[12];
  const double vibro_w = L.work_walls_injected, vibro_d = sim->dissipated_energy();
  std::cout << "energy over 0.2 s: W_walls vibro " << vibro_w << " J, LAMMPS " << lammps_w
            << " J; dissipated vibro " << vibro_d << " J, LAMMPS " << lammps_d
            << " J; gravity work vs -dPE: " << L.work_gravity << " vs "
            << -(sim->gravitational_energy() - pe0) << "\n";
  // Integrals over 40 drive periods of a chaotic bed: the two runs decorrelate after ~2000
  // steps, so they agree statistically; KE/grain varies by 0.4 % between runs, wall work is a
  // sum of ~40 periods of injected energy: 3 % covers the measured spread with margin.
  EXPECT_NEAR(vibro_w, lammps_w, 0.03 * lammps_w);
  EXPECT_NEAR(vibro_d, lammps_d, 0.03 * lammps_d);
  // Gravity's work equals minus the potential energy change up to an O(dt^2) boundary term.
  EXPECT_NEAR(L.work_gravity, -(sim->gravitational_energy() - pe0), 1e-6 * std::fabs(pe0));
}

}  // namespace
}  // namespace vibro::testing
