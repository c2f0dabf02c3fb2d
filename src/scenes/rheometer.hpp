#pragma once
// scene.kind: rheometer — the seed's vibrated vane rheometer (docs/model.md, Apparatus).
//   Container: a flat disk of radius disk_radius at z = 0, a cone from the disk's rim up to the
//   cylinder (radius R) at z = cone_height, the cylinder up to `height`; all three follow the
//   drive dz = A sin(2 pi f t).
//   Vane: an AxisRotor blade (bodies/axis_rotor.hpp) on the vertical axis, held at rest while
//   the packing is prepared, then driven by the constant torque.
//   Lid: of mass M = p pi R^2 / g, free along z: glued spheres (scene.lid.model: spheres, a
//   VerticalSlider, bodies/vertical_slider.hpp) or a flat frictional plate (plate, a PlateLid,
//   bodies/plate_lid.hpp: an analytic plane facing down).
// Preparation (without scene.packing): grains inserted at random above the funnel (outside the
// vane; or on a simple cubic lattice, scene.prepare.insertion), poured while the container
// shakes (scene.prepare.pour_shake; the seed's "high-amplitude shaking during the pouring"),
// settled with the walls at rest, compacted by strong shaking
// (scene.prepare.compact), rested, the lid placed just above the highest grain and settled.
// Each shaking lasts a whole number of periods, so the walls end where they started. The packing
// can be saved (scene.save_packing) and reused (scene.packing).
#include <map>
#include <memory>
#include <string>

#include "bodies/axis_rotor.hpp"
#include "bodies/lid.hpp"
#include "bodies/vertical_slider.hpp"  // LidLattice, for the parameters record
#include "config/dem_config.hpp"
#include "engine/simulation.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro::scenes {

std::vector<Wall> rheometer_walls(const config::RheometerSpec& r);

// Lid mass from the pressure: M = p pi R^2 / |g| [kg].
double rheometer_lid_mass(const config::RheometerSpec& r, const Vec3& gravity);

// A ready measuring run: drive (A, f) set, the clock at 0, the vane free under its torque.
std::unique_ptr<Simulation> build_rheometer(const config::DemConfig& c,
                                            const PrepareProgress& progress = {}, int threads = 1);

// The packing a run starts from, as /summary attributes: solid fraction, bed height (the lid's
// underside), lid z, top of the highest grain (packing_*; scenes/rheometer_packing_metrics.hpp),
// whether they were recorded at preparation (1) or computed on load from an older packing (0),
// and the shaken pour it was prepared with (NaN and packing_preparation_known = 0 when the
// packing predates that record). `sim` must be the freshly built simulation.
std::map<std::string, double> rheometer_packing_summary(const config::DemConfig& c,
                                                        const Simulation& sim);

// The bodies of a rheometer simulation, or null where the scene has none.
std::shared_ptr<AxisRotor> find_vane(const Simulation& sim);
std::shared_ptr<Lid> find_lid(const Simulation& sim);

}  // namespace vibro::scenes
