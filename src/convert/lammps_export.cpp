#include "convert/lammps_export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "scenes/rheometer.hpp"

namespace vibro::convert {

namespace fs = std::filesystem;

namespace {

// Full double precision, shortest form that round-trips.
std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool is_infinite_bound(double v) { return std::fabs(v) >= 1e29; }

std::string bound(double v) {
  if (is_infinite_bound(v)) return "INF";
  return num(v);
}

bool parallel_to_z(const Vec3& n) {
  return std::fabs(n.x()) < 1e-14 && std::fabs(n.y()) < 1e-14 && std::fabs(n.z()) > 0.0;
}

// A disk is exported as an infinite plane (LAMMPS has no finite disk region with an open rim):
// faithful only where a cone of the same scene starts at its rim, shielding the plane beyond it.
bool disk_rim_closed(const Disk& d, const std::vector<Wall>& walls) {
  if (!parallel_to_z(d.normal)) return false;
  const double tol = 1e-9;
  for (const Wall& w : walls) {
    if (const auto* c = std::get_if<Cone>(&w.shape)) {
      if (std::fabs(c->cx - d.center.x()) < tol && std::fabs(c->cy - d.center.y()) < tol &&
          ((std::fabs(c->z_bottom - d.center.z()) < tol &&
            std::fabs(c->r_bottom - d.radius) < tol) ||
           (std::fabs(c->z_top - d.center.z()) < tol && std::fabs(c->r_top - d.radius) < tol))) {
        return true;
      }
    }
  }
  return false;
}

struct Written {
  std::string region, comment;
};

Written region_for(const Wall& w, const std::string& id, bool moving) {
  std::ostringstream r, why;
  const std::string move = moving ? " move NULL NULL v_dz" : "";
  if (const auto* p = std::get_if<Plane>(&w.shape)) {
    r << "region " << id << " plane " << num(p->point.x()) << " " << num(p->point.y()) << " "
      << num(p->point.z()) << " " << num(p->normal.x()) << " " << num(p->normal.y()) << " "
      << num(p->normal.z()) << " side in units box" << move;
    why << "vibro plane: region plane (rw = 0)";
  } else if (const auto* c = std::get_if<Cylinder>(&w.shape)) {
    r << "region " << id << " cylinder z " << num(c->cx) << " " << num(c->cy) << " "
      << num(c->radius) << " " << bound(c->zmin) << " " << bound(c->zmax)
      << " side in open 1 open 2 units box" << move;
    why << "vibro cylinder: region cylinder, end faces open (rw = -2R)";
  } else if (const auto* k = std::get_if<Cone>(&w.shape)) {
    r << "region " << id << " cone z " << num(k->cx) << " " << num(k->cy) << " " << num(k->r_bottom)
      << " " << num(k->r_top) << " " << num(k->z_bottom) << " " << num(k->z_top)
      << " side in open 1 open 2 units box" << move;
    why << "vibro cone: region cone, end faces open (rw = -2 r_local)";
  } else {
    const auto& d = std::get<Disk>(w.shape);
    r << "region " << id << " plane " << num(d.center.x()) << " " << num(d.center.y()) << " "
      << num(d.center.z()) << " 0 0 " << (d.normal.z() > 0.0 ? "1" : "-1") << " side in units box"
      << move;
    why << "vibro disk (radius " << num(d.radius)
        << " m): region plane through its centre; its rim is closed by a cone";
  }
  return {r.str(), why.str()};
}

struct BodyGroups {
  std::vector<int> vane, lid;  // particle indices
};

}  // namespace

void check_walls_exportable(const std::vector<Wall>& walls) {
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = walls[k];
    std::ostringstream ns;
    ns << "walls[" << k << "]";
    const std::string name = w.name.empty() ? ns.str() : w.name;
    if (const auto* d = std::get_if<Disk>(&w.shape)) {
      if (!disk_rim_closed(*d, walls)) {
        throw InputError("wall '" + name +
                         "' (disk) cannot be exported to LAMMPS: it is written as a region "
                         "plane, which has no rim, so the disk needs a normal along z and a cone "
                         "of the same scene starting at its rim (radius and height)");
      }
    }
    if (const auto* p = std::get_if<Plane>(&w.shape)) {
      if (!(std::fabs(p->normal.norm() - 1.0) < 1e-9)) {
        throw InputError("wall '" + name +
                         "' (plane) cannot be exported: its normal is not a "
                         "unit vector");
      }
    }
  }
}

void check_scene_exportable(const config::DemConfig& c) {
  if (c.kind == config::SceneKind::kRheometer && c.rheo.lid_model == config::LidModel::kPlate) {
    throw InputError(
        "config key 'scene.lid.model' is 'plate': the plate lid has no LAMMPS "
        "equivalent (fix wall/gran walls have no mass and no equation of motion); "
        "export the scene with model 'spheres' (a fix rigid clump) or 'none'");
  }
  check_walls_exportable(config_walls(c));
}

std::vector<Wall> config_walls(const config::DemConfig& c) {
  if (c.kind == config::SceneKind::kRheometer) return scenes::rheometer_walls(c.rheo);
  return c.walls;
}

namespace {
// Flushes and closes a text output, throwing if any write failed: a buffered stream reports a
// full disk or a file-size limit only when flushed, so checking before close would miss it.
void finish_text_file(std::ofstream& out, const fs::path& path) {
  out.flush();
  const bool ok = static_cast<bool>(out);
  out.close();
  if (!ok || out.fail()) {
    throw RuntimeFailure("cannot write " + path.string() + " (disk full or file too large?)");
  }
}
// The scene's particles as LAMMPS sees them: type 1 grains, 2 vane members, 3 lid members.
struct ExportScene {
  const ParticleState& p;
  std::shared_ptr<AxisRotor> vane;
  std::shared_ptr<Lid> lid;
  std::vector<int> type;
  LammpsExportInfo info;
};

ExportScene classify(const config::DemConfig& c, const Simulation& sim) {
  ExportScene e{sim.particles(), scenes::find_vane(sim), scenes::find_lid(sim), {}, {}};
  const ParticleState& p = e.p;
  const auto& vane = e.vane;
  const auto& lid = e.lid;
  std::vector<int>& type = e.type;
  type.assign(p.size(), 1);
  LammpsExportInfo& info = e.info;
  if (vane) {
    for (int i : vane->members()) type[static_cast<std::size_t>(i)] = 2;
    info.vane_members = static_cast<int>(vane->members().size());
  }
  if (lid) {
    for (int i : lid->members()) type[static_cast<std::size_t>(i)] = 3;
    info.lid_members = static_cast<int>(lid->members().size());
  }
  info.grains = static_cast<int>(p.size()) - info.vane_members - info.lid_members;
  info.steps = c.steps;

  return e;
}

// The export's folder is built as DIR.partial and renamed at the end: refuses a DIR that is not a
// new or empty directory, or whose parent does not exist.
fs::path start_partial_dir(const std::string& dir) {
  const fs::path final_dir = dir;
  std::error_code ec;
  if (fs::exists(final_dir, ec)) {
    if (!fs::is_directory(final_dir, ec) || !fs::is_empty(final_dir, ec)) {
      throw InputError("--dir '" + dir +
                       "' exists and is not an empty directory; give a new "
                       "directory (nothing was written)");
    }
  }
  const fs::path parent = final_dir.has_parent_path() ? final_dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    throw InputError("--dir '" + dir + "': parent directory '" + parent.string() +
                     "' does not exist");
  }
  const fs::path partial = final_dir.string() + ".partial";
  fs::remove_all(partial, ec);
  if (!fs::create_directory(partial, ec)) {
    throw InputError("--dir '" + dir + "': cannot create '" + partial.string() + "'");
  }
  return partial;
}

// data.lmp: the box (the atoms' extent with a margin), atoms with diameter and density, velocities.
void write_data_file(const ExportScene& e, const fs::path& partial) {
  const ParticleState& p = e.p;
  const auto& lid = e.lid;
  const std::vector<int>& type = e.type;
  const LammpsExportInfo& info = e.info;
  // Box: the atoms' extent with a generous margin (boundary f f f; lost atoms are an error).
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
  }
  if (p.size() == 0) throw InputError("the scene has no particles: nothing to export");
  const double margin = std::max(0.05, 0.5 * (hi - lo).maxCoeff());
  const double four_thirds_pi = 4.0 / 3.0 * std::numbers::pi;

  // Lid members: vibro's lid mass M is its own; LAMMPS' fix rigid body mass is the members' sum,
  // so each member carries M / n (the member masses vibro stores are already M / n).
  const double lid_member_mass =
      lid ? lid->body_mass() / static_cast<double>(info.lid_members) : 0.0;
  std::ofstream d(partial / "data.lmp");
  d << "vibro lammps-export: " << info.grains << " grains, " << info.vane_members
    << " vane members, " << info.lid_members << " lid members\n\n";
  d << p.size() << " atoms\n3 atom types\n\n";
  d << num(lo.x() - margin) << " " << num(hi.x() + margin) << " xlo xhi\n";
  d << num(lo.y() - margin) << " " << num(hi.y() + margin) << " ylo yhi\n";
  d << num(lo.z() - margin) << " " << num(hi.z() + margin) << " zlo zhi\n\n";
  d << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double m = type[i] == 3 ? lid_member_mass : p.mass[i];
    const double rho = m / (four_thirds_pi * r * r * r);
    d << i + 1 << " " << type[i] << " " << num(2.0 * r) << " " << num(rho) << " " << num(p.x[i].x())
      << " " << num(p.x[i].y()) << " " << num(p.x[i].z()) << "\n";
  }
  d << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    d << i + 1 << " " << num(p.v[i].x()) << " " << num(p.v[i].y()) << " " << num(p.v[i].z()) << " "
      << num(p.omega[i].x()) << " " << num(p.omega[i].y()) << " " << num(p.omega[i].z()) << "\n";
  }
  finish_text_file(d, partial / "data.lmp");
}

// in.lmp: the contact law, walls as regions moving with the drive, gravity, the vane's torque as
// member forces, the rigid bodies, the observables and the run.
void write_input_file(const config::DemConfig& c, const Simulation& sim, const ExportScene& e,
                      const fs::path& partial, const std::string& gran) {
  const ParticleState& p = e.p;
  const auto& vane = e.vane;
  const auto& lid = e.lid;
  const LammpsExportInfo& info = e.info;
  const std::vector<Wall>& walls = sim.walls();
  const Drive& drv = sim.drive();
  const std::int64_t every = std::max<std::int64_t>(1, c.observe_every);
  std::ofstream in(partial / "in.lmp");
  in << "# vibro lammps-export (see README.txt). Run: OMPI_MCA_btl=self lmp -in in.lmp\n"
     << "# Variables: -var steps N (default: the config's), -var dump_every N (0: no dump)\n"
     << "units           si\natom_style      sphere\ndimension       3\nboundary        f f f\n"
     << "newton          off\ncomm_modify     vel yes\natom_modify     map array\n"
     << "variable        steps index " << c.steps << "\n"
     << "variable        dump_every index 0\n"
     << "variable        obs_every index " << every << "\n"
     << "read_data       data.lmp\n"
     << "group           grains type 1\n";
  if (vane) in << "group           vane type 2\n";
  if (lid) in << "group           lid type 3\n";
  in << "pair_style      gran/hertz/history " << gran << "\npair_coeff      * *\n"
     << "neighbor        " << num(c.skin_m) << " bin\n"
     << "neigh_modify    delay 0 every 1 check yes";
  if (vane) in << " exclude group vane vane";
  if (lid) in << " exclude group lid lid";
  in << "\ntimestep        " << num(sim.dt()) << "\n";
  in << "# drive: dz(t) = offset + A sin(2 pi f t + phase); moving regions get the backward\n"
     << "# difference (dz(t_n) - dz(t_n-1))/dt as wall velocity (0 at step 0)\n"
     << "variable        dz equal " << num(drv.offset_m) << "+" << num(drv.amplitude_m)
     << "*sin(2.0*PI*" << num(drv.frequency_hz) << "*time+" << num(drv.phase_rad) << ")\n";
  for (std::size_t k = 0; k < walls.size(); ++k) {
    std::ostringstream ids;
    ids << "w" << k + 1;
    const std::string id = ids.str();
    const Written wr = region_for(
        walls[k], id, walls[k].moving && (drv.amplitude_m != 0.0 || drv.offset_m != 0.0));
    in << "# " << (walls[k].name.empty() ? id : walls[k].name) << ": " << wr.comment << "\n"
       << wr.region << "\n"
       << "fix             " << id << " all wall/gran/region hertz/history " << gran << " region "
       << id << "\n";
  }
  const double g = c.gravity.norm();
  if (g > 0.0) {
    in << "fix             grav all gravity " << num(g) << " vector " << num(c.gravity.x() / g)
       << " " << num(c.gravity.y() / g) << " " << num(c.gravity.z() / g) << "\n";
  }
  if (vane) {
    const Vec3& pv = vane->pivot();
    double s = 0.0;
    for (int i : vane->members()) {
      const Vec3 d = p.x[static_cast<std::size_t>(i)] - pv;
      s += d.x() * d.x() + d.y() * d.y();
    }
    const std::string k = num(vane->external_torque() / s);
    in << "# vane torque T = " << num(vane->external_torque()) << " N m as member forces "
       << "(T/S)(-(y-py), x-px, 0), S = sum (x-px)^2+(y-py)^2 = " << num(s)
       << " m^2 (constant under rotation about the axis; net force 0)\n"
       << "variable        vfx atom -" << k << "*(y-" << num(pv.y()) << ")\n"
       << "variable        vfy atom " << k << "*(x-" << num(pv.x()) << ")\n"
       << "fix             vtorque vane addforce v_vfx v_vfy 0.0\n"
       << "variable        vlz atom (x-" << num(pv.x()) << ")*vy-(y-" << num(pv.y()) << ")*vx\n"
       << "variable        vr2 atom (x-" << num(pv.x()) << ")^2+(y-" << num(pv.y()) << ")^2\n"
       << "compute         vane_l vane reduce sum v_vlz v_vr2\n"
       << "variable        vane_omega equal c_vane_l[1]/c_vane_l[2]\n";
  }
  if (lid) in << "compute         lid_z lid reduce ave z\n";
  in << "compute         ke_g grains ke/atom\ncompute         ke_sum grains reduce sum c_ke_g\n"
     << "variable        ke_grain equal c_ke_sum/" << info.grains << "\n";
  if (vane || lid) {
    in << "group           bodies union" << (vane ? " vane" : "") << (lid ? " lid" : "") << "\n"
       << "fix             rigid bodies rigid group " << (vane && lid ? 2 : 1)
       << (vane ? " vane" : "") << (lid ? " lid" : "");
    int b = 1;
    if (vane) {
      in << " force " << b << " off off off torque " << b << " off off on";
      ++b;
    }
    if (lid) in << " force " << b << " off off on torque " << b << " off off off";
    in << "\n";
  }
  in << "fix             integrate grains nve/sphere\n";
  std::string obs = "v_ke_grain";
  if (vane) obs = "v_vane_omega " + obs;
  if (lid) obs = (vane ? "v_vane_omega c_lid_z v_ke_grain" : "c_lid_z v_ke_grain");
  in << "# observables.txt: step " << obs << " (vane omega [rad/s], lid z [m], grain KE [J])\n"
     << "fix             obs all ave/time ${obs_every} 1 ${obs_every} " << obs
     << " file observables.txt format \" %.17g\"\n"
     << "if \"${dump_every} > 0\" then &\n"
     << "  \"dump traj all custom ${dump_every} traj.dump id x y z vx vy vz omegax omegay "
        "omegaz\" &\n"
     << "  \"dump_modify traj format float %.17g sort id\"\n"
     << "thermo_style    custom step time " << obs << "\n"
     << "thermo_modify   lost error\n"
     << "thermo          ${obs_every}\n"
     << "run             ${steps}\n";
  finish_text_file(in, partial / "in.lmp");
}

// README.txt: how the export maps vibro's scene onto LAMMPS, and the known differences.
void write_readme(const config::DemConfig& c, const Simulation& sim, const ExportScene& e,
                  const fs::path& partial, const std::string& gran) {
  const LammpsExportInfo& info = e.info;
  const Drive& drv = sim.drive();
  const std::int64_t every = std::max<std::int64_t>(1, c.observe_every);
  std::ofstream r(partial / "README.txt");
  r << "LAMMPS export of a vibro scene (vibro lammps-export), for LAMMPS 29Sep2021 with the\n"
       "GRANULAR and RIGID packages. Run: OMPI_MCA_btl=self lmp -in in.lmp -log log.lammps\n"
       "(-var steps N to change the length; -var dump_every N for traj.dump).\n\n"
       "Mapping\n"
       "- atom id k = vibro particle index k-1 (vibro's order: free grains, vane members, lid "
       "members)\n"
       "- type 1: grains ("
    << info.grains << "), nve/sphere; type 2: vane members (" << info.vane_members
    << "); type 3: lid members (" << info.lid_members
    << ")\n"
       "- masses: density = vibro mass / (4/3 pi r^3) (LAMMPS recomputes m from r and density,\n"
       "  equal to vibro's up to round-off); lid member density so that the members' masses sum\n"
       "  to vibro's lid mass M\n"
       "- contact: pair gran/hertz/history "
    << gran
    << " (kn kt gamma_n gamma_t mu dampflag),\n"
       "  the same law for every wall (fix wall/gran/region hertz/history, one per vibro wall)\n"
       "- walls: plane -> region plane; cylinder -> region cylinder z ... open 1 open 2;\n"
       "  cone -> region cone z ... open 1 open 2; disk -> region plane through its centre\n"
       "  (accepted only where a cone closes its rim). Never a union region (spurious kicks at\n"
       "  the junctions).\n"
       "- drive: moving walls are regions with move NULL NULL v_dz, dz = offset + A sin(2 pi f "
       "t\n"
       "  + phase), A = "
    << num(drv.amplitude_m) << " m, f = " << num(drv.frequency_hz)
    << " Hz;\n"
       "  LAMMPS uses the backward difference (dz(t_n) - dz(t_n-1))/dt as wall velocity (0 at\n"
       "  step 0): vibro reproduces it only with drive.velocity: backward_difference\n"
       "- vane: fix rigid body with force off off off, torque off off on (rotation about z "
       "only);\n"
       "  torque T as member forces (T/S)(-(y-py), x-px, 0), S = sum of squared distances to "
       "the\n"
       "  axis (fix addforce; no EXTRA-FIX/addtorque in this LAMMPS); omega from the members'\n"
       "  velocities: sum (dx vy - dy vx) / sum (dx^2 + dy^2)\n"
       "- lid: fix rigid body with force off off on, torque off off off (z translation only)\n"
       "- bodies: neigh_modify exclude within each body; pair and wall contacts with members\n"
       "  use the body mass in m* (LAMMPS' fix rigid mass), as vibro does\n"
       "- gravity: fix gravity on all atoms (vibro applies M g to the lid itself; on the vane\n"
       "  it has no z torque)\n"
       "- dt = "
    << num(sim.dt()) << " s, skin = " << num(c.skin_m)
    << " m (delay 0 every 1 check yes), steps = " << c.steps
    << "\n"
       "- observables.txt every "
    << every
    << " steps: vane omega [rad/s], lid z [m], grain\n"
       "  translational KE per grain [J] (as present)\n\n"
       "Known differences\n"
       "- wall velocity: backward difference in LAMMPS (see above)\n"
       "- vibro's cylinder and cone clamp the closest point to their end rims, so a grain whose\n"
       "  centre is just outside a wall's z range still sees its rim; LAMMPS' open-faced\n"
       "  regions give no contact for a centre outside [lo, hi]. This matters only at the\n"
       "  cone-cylinder junction and the disk rim.\n"
       "- a disk is an infinite plane here (its rim is not modelled; the cone shields it)\n"
       "- fix rigid integrates the bodies with its own velocity Verlet (quaternion, Richardson\n"
       "  iteration for the orientation) rather than vibro's 1-DOF angle/height update; both\n"
       "  are second order, so trajectories agree to O(dt^2) per step, not to round-off\n"
       "- the initial tangential history is zero in both (the packing stores none); LAMMPS'\n"
       "  setup step does not update it, as vibro's\n";
  finish_text_file(r, partial / "README.txt");
}

}  // namespace

LammpsExportInfo write_lammps_export(const config::DemConfig& c, const Simulation& sim,
                                     const std::string& dir) {
  check_scene_exportable(c);  // before the walls: a plate lid's wall would pass as a plane
  check_walls_exportable(sim.walls());
  const fs::path final_dir = dir;
  const fs::path partial = start_partial_dir(dir);
  struct Cleanup {
    fs::path p;
    bool armed = true;
    ~Cleanup() {
      std::error_code e;
      if (armed) fs::remove_all(p, e);
    }
  } cleanup{partial};
  const ExportScene e = classify(c, sim);
  write_data_file(e, partial);
  const Material& m = sim.material();
  const std::string gran = num(m.kn) + " " + num(m.kt) + " " + num(m.gamma_n) + " " +
                           num(m.gamma_t) + " " + num(m.mu) + " " +
                           (m.tangential_damping ? "1" : "0");
  write_input_file(c, sim, e, partial, gran);
  write_readme(c, sim, e, partial, gran);
  std::error_code ec;
  if (fs::exists(final_dir, ec)) fs::remove(final_dir, ec);  // an empty directory
  io::commit_partial(partial.string(), dir);
  cleanup.armed = false;
  return e.info;
}

}  // namespace vibro::convert
