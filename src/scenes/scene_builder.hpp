#pragma once
// Turns a validated config into a ready Simulation: `particles` places the listed grains;
// `shaken_box` inserts grains at random non-overlapping positions (from the seed), lets them
// settle under gravity with the walls at rest, and restarts the clock for the shaking run.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "bodies/axis_rotor.hpp"
#include "bodies/lid.hpp"
#include "config/dem_config.hpp"
#include "engine/simulation.hpp"

namespace vibro::scenes {

// Progress callback for long preparation phases (settling): (phase, fraction done).
using PrepareProgress = std::function<void(const std::string&, double)>;

// A prepared scene: the simulation and, where the scene has them, its bodies and the record of
// the packing it starts from (rheometer: /summary's packing_* values). It hands out its
// simulation like a pointer (scene->step(), *scene).
struct Scene {
  std::unique_ptr<Simulation> sim;
  std::shared_ptr<AxisRotor> vane;  // null without a vane
  std::shared_ptr<Lid> lid;         // null without a lid
  std::map<std::string, double> packing_record;
  Simulation* operator->() const { return sim.get(); }
  Simulation& operator*() const { return *sim; }
};

// `threads` is the OpenMP thread count of the Simulation (preparation phases included).
Scene build_scene(const config::DemConfig& config, const PrepareProgress& progress = {},
                  int threads = 1);

// Input checks shared by scenes: overlaps beyond a tolerance and grains on the wrong side of a
// wall raise InputError naming the grains.
// Helpers shared by the scene builders.
double sphere_mass(double radius, double density);
SimulationSetup common_setup(const config::DemConfig& c);
// Refuses (InputError) a dt too coarse for the shortest contact time among `grains`, at impacts
// of time.max_impact_velocity or, for a pour (shaken box, rheometer without scene.packing), at
// the speed its grains fall onto the floor with: then naming the key that sets the pour's height
// (scene.insert.zmax, scene.container.height, scene.prepare.insertion.spacing). Grains of kind
// particles may not fall faster than time.max_impact_velocity.
void check_dt(const config::DemConfig& c, const ParticleState& grains);
// check_dt for a pour before its grains are inserted (refused at once, before the insertion's
// grids are allocated): the highest grain's centre can be at z = `top_z_m`.
void check_pour_height(const config::DemConfig& c, double top_z_m, double radius_m, double mass_kg);
// Orders grains by cell (one `cell` per cell, z then y then x) and renumbers ids in that order.
void sort_spatially(ParticleState& p, double cell);
// Orders grains by x (ties by their current order) and renumbers ids in that order. Threads own
// contiguous index ranges, so in this order a range boundary is a plane across the bed: in the
// rheometer's flat bed about 280 contact candidates cross it, against about 830 for the
// z-layered order of sort_spatially (bench/NOTES.md).
void sort_along_x(ParticleState& p);

void check_initial_state(const ParticleState& p, const std::vector<Wall>& walls,
                         double overlap_tolerance);

}  // namespace vibro::scenes
