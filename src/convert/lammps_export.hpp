#pragma once
// `vibro lammps-export`: a LAMMPS data file + input reproducing a vibro scene and its initial
// state (grains, walls, drive, and the rheometer's vane and lid as `fix rigid` bodies).
//   DIR/data.lmp   atoms (type 1 grains, 2 vane members, 3 lid members), velocities
//   DIR/in.lmp     units si, gran/hertz/history, one fix wall/gran/region per vibro wall
//   DIR/README.txt what maps to what and the known differences
// The directory is written as DIR.partial and renamed onto DIR when complete; an existing
// non-empty DIR is refused (InputError), so a failed export leaves nothing behind.
#include <string>
#include <vector>

#include "config/dem_config.hpp"
#include "engine/simulation.hpp"
#include "geometry/wall.hpp"

namespace vibro::convert {

struct LammpsExportInfo {
  int grains = 0, vane_members = 0, lid_members = 0;
  std::int64_t steps = 0;
};

// InputError naming the first wall that cannot be expressed as a LAMMPS region (a disk whose
// rim is not closed by a cone of the same scene: LAMMPS' plane region has no rim).
void check_walls_exportable(const std::vector<Wall>& walls);

// InputError if the scene has a part LAMMPS cannot express: the plate lid (scene.lid.model:
// plate) is a wall with a mass and a degree of freedom, and LAMMPS walls carry neither.
void check_scene_exportable(const config::DemConfig& c);

// The walls `vibro dem` would build for this config (checked before any scene preparation).
std::vector<Wall> config_walls(const config::DemConfig& c);

// Writes the three files for a prepared scene (the Simulation scenes::build_scene returned).
LammpsExportInfo write_lammps_export(const config::DemConfig& c, const Simulation& sim,
                                     const std::string& dir);

}  // namespace vibro::convert
