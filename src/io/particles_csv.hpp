#pragma once
// A particle list as CSV with the header id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density (SI units):
// read as the grains of a `particles` scene, written from a state (full precision).
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "state/particle_spec.hpp"
#include "state/particle_state.hpp"

namespace vibro::io {

std::vector<ParticleSpec> read_particles_csv(const std::string& path);

// Writes the state in the same CSV layout (full precision), atomically; density from mass and
// radius.
void write_particles_csv(const std::string& path, const ParticleState& p);
// The same, written and flushed (write errors thrown) but not yet renamed: commit() does that.
AtomicOutputFile stage_particles_csv(const std::string& path, const ParticleState& p);

}  // namespace vibro::io
