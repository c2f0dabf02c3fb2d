#include "scenes/shaken_box.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "scenes/insertion_bound.hpp"

namespace vibro::scenes {

void insert_random(const config::DemConfig& c, ParticleState& p) {
  const config::ShakenBoxSpec& b = c.box;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = b.radius_m;
  const double rmax = b.insert_radius_m - r;
  if (rmax <= 0.0) throw InputError("scene.insert.radius must exceed the grain radius");
  const double h = b.insert_zmax_m - b.insert_zmin_m;
  std::ostringstream region;
  region << "(radius " << b.insert_radius_m << " m, z from " << b.insert_zmin_m << " to "
         << b.insert_zmax_m << " m)";
  check_insertion_fraction("scene.count", b.count, r,
                           std::numbers::pi * b.insert_radius_m * b.insert_radius_m * h,
                           region.str(), "enlarge scene.insert or lower scene.count");
  // A pour from too high for dt is refused before the insertion's grid is allocated.
  check_pour_height(c, b.insert_zmax_m - r, r, sphere_mass(r, b.density_kg_m3));
  // Cell hash of accepted grains for the overlap test (cell = one diameter).
  const double cell = 2.0 * r;
  const InsertionGrid g =
      insertion_grid("scene.insert", 2.0 * b.insert_radius_m, h, cell, region.str());
  const int nx = g.nxy;
  const int nz = g.nz;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * nx * nz);
  auto cell_of = [&](const Vec3& q, int d) {
    const double lo =
        d == 2 ? b.insert_zmin_m : (d == 0 ? b.insert_cx : b.insert_cy) - b.insert_radius_m;
    return static_cast<int>((q[d] - lo) / cell) + 1;
  };
  const std::int64_t max_attempts = 2000 * b.count + 100000;
  std::int64_t attempts = 0;
  while (static_cast<std::int64_t>(p.size()) < b.count) {
    if (++attempts > max_attempts) {
      std::ostringstream s;
      s << "scene.count = " << b.count << ": only " << p.size()
        << " grains fit without overlap in the insertion region (radius " << b.insert_radius_m
        << " m, z from " << b.insert_zmin_m << " to " << b.insert_zmax_m
        << " m); enlarge scene.insert";
      throw InputError(s.str());
    }
    const double rho = rmax * std::sqrt(u(rng));
    const double phi = 2.0 * std::numbers::pi * u(rng);
    const Vec3 q(b.insert_cx + rho * std::cos(phi), b.insert_cy + rho * std::sin(phi),
                 b.insert_zmin_m + r + (b.insert_zmax_m - b.insert_zmin_m - 2 * r) * u(rng));
    const int ix = cell_of(q, 0), iy = cell_of(q, 1), iz = cell_of(q, 2);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const auto& bucket =
              grid[(static_cast<std::size_t>(iz + dz) * nx + iy + dy) * nx + ix + dx];
          for (int j : bucket) {
            if ((p.x[j] - q).squaredNorm() < 4.0 * r * r) {
              free = false;
              break;
            }
          }
        }
    if (!free) continue;
    grid[(static_cast<std::size_t>(iz) * nx + iy) * nx + ix].push_back(static_cast<int>(p.size()));
    p.add(static_cast<std::int64_t>(p.size()) + 1, q, Vec3::Zero(), Vec3::Zero(), r,
          sphere_mass(r, b.density_kg_m3));
  }
}

std::unique_ptr<Simulation> build_shaken_box(const config::DemConfig& c, SimulationSetup s,
                                             const PrepareProgress& progress, int threads) {
  insert_random(c, s.particles);
  check_dt(c, s.particles);
  sort_spatially(s.particles, 2.0 * c.box.radius_m);
  check_initial_state(s.particles, s.walls, 0.0);
  const Drive shaking = s.drive;
  s.drive = Drive{};  // walls at rest while settling
  auto sim = std::make_unique<Simulation>(std::move(s));
  sim->set_threads(threads);
  const auto settle_steps = static_cast<std::int64_t>(std::llround(c.box.settle_time_s / c.dt_s));
  sim->setup();
  const std::int64_t chunk = std::max<std::int64_t>(1, settle_steps / 100);
  for (std::int64_t k = 0; k < settle_steps; k += chunk) {
    sim->run(std::min(chunk, settle_steps - k));
    if (progress)
      progress("settling", static_cast<double>(k + chunk) / static_cast<double>(settle_steps));
  }
  for (auto& w : sim->mutable_particles().omega) w.setZero();
  for (auto& v : sim->mutable_particles().v) v.setZero();
  sim->set_drive(shaking);
  sim->reset_clock();
  sim->setup();
  return sim;
}

}  // namespace vibro::scenes
