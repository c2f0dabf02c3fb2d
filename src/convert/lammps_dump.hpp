#pragma once
// Conversions of a run's H5MD trajectory for viewers:
//  - a LAMMPS text dump (`ITEM: TIMESTEP ... ITEM: ATOMS id type radius x y z vx vy vz omegax
//    omegay omegaz`) that OVITO reads (it maps `radius` to the particle radius by itself);
//  - an XDMF sidecar describing the frames, so ParaView opens the HDF5 file directly.
#include <cstdint>
#include <string>
#include <vector>

namespace vibro::convert {

// Which frames a dump takes: the trajectory (every particle group under /particles but the
// snapshots: free grains, vane and lid members) or the snapshots.
enum class DumpSource { kTrajectory, kSnapshots };

// Writes every frame of `source` of `h5_path` (or only frames whose time lies in
// [t_min, t_max]) to `dump_path`, atomically. Returns the number of frames written. A particle's
// id is its 1-based index in the engine's order (the same in the trajectory and the snapshots);
// its type is its H5MD species: 1 free grain, 2 vane member, 3 lid member (particle_species in
// io/h5md_writer.hpp). InputError naming the file if it has no frames of that source.
std::int64_t write_lammps_dump(const std::string& h5_path, const std::string& dump_path,
                               double t_min = -1e300, double t_max = 1e300,
                               DumpSource source = DumpSource::kTrajectory);

// The particle groups of the trajectory in `h5_path` (those of /particles with a position
// element, but "snapshots"), sorted by name.
std::vector<std::string> trajectory_groups(const std::string& h5_path);

// How an XDMF file at `xdmf_path` names `h5_path`: the relative path from the XDMF file's folder
// (both made absolute and free of symbolic links first), or the absolute path when no relative
// one exists.
std::string xdmf_reference(const std::string& h5_path, const std::string& xdmf_path);

// Writes an XDMF 2 file describing the HDF5 one: one temporal collection of polyvertex grids per
// particles group present (each trajectory group, and "snapshots"), with radius, species, id,
// velocity and angular velocity, referencing the datasets by hyperslab through
// xdmf_reference(). InputError if the file has neither trajectory nor snapshots.
void write_xdmf_sidecar(const std::string& h5_path, const std::string& xdmf_path);

}  // namespace vibro::convert
