#pragma once
// Conversions of a run's H5MD trajectory for viewers:
//  - a LAMMPS text dump (`ITEM: TIMESTEP ... ITEM: ATOMS id type radius x y z vx vy vz wx wy wz`)
//    that OVITO reads;
//  - an XDMF sidecar describing the frames, so ParaView opens the HDF5 file directly.
#include <string>

namespace vibro::io {

// Writes every frame of `h5_path` (or only frames whose time lies in [t_min, t_max]) to
// `dump_path`, atomically. Returns the number of frames written.
std::int64_t write_lammps_dump(const std::string& h5_path, const std::string& dump_path,
                               double t_min = -1e300, double t_max = 1e300);

// Writes an XDMF 2 file next to the HDF5 one: a temporal collection of polyvertex grids with
// radius, velocity and angular velocity attributes, referencing the datasets by hyperslab.
void write_xdmf_sidecar(const std::string& h5_path, const std::string& xdmf_path);

}  // namespace vibro::io
