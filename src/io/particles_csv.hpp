#pragma once
// Reads a particle list from CSV with the header id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density.
#include <string>
#include <vector>

#include "io/dem_config.hpp"

namespace vibro::io {
std::vector<ParticleSpec> read_particles_csv(const std::string& path);
}  // namespace vibro::io

#include "engine/particle_state.hpp"
#include "io/atomic_file.hpp"

namespace vibro::io {
// Writes the state in the same CSV layout (full precision), atomically; density from mass and
// radius.
void write_particles_csv(const std::string& path, const ParticleState& p);
// The same, written and flushed (write errors thrown) but not yet renamed: commit() does that.
AtomicOutputFile stage_particles_csv(const std::string& path, const ParticleState& p);
}  // namespace vibro::io
