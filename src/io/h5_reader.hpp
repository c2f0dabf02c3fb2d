#pragma once
// Reads back what H5mdWriter writes, for tests, analysis checks and checkpoint restarts. Each
// call opens the file read-only; a missing or unreadable file or object throws InputError that
// names the file and the object.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace vibro::io {

// The three datasets of a time-dependent H5MD element (time may be empty if absent).
struct TimeSeries {
  std::vector<std::int64_t> step;
  std::vector<double> time;
  std::vector<double> value;
};

// /observables/<name>/value, and the whole series.
std::vector<double> read_observable(const std::string& path, const std::string& name);
TimeSeries read_observable_series(const std::string& path, const std::string& name);
// Names of the groups under /observables, sorted; empty if there is no /observables.
std::vector<std::string> observable_names(const std::string& path);

// /summary's numeric attributes (integers converted to double); string attributes are skipped.
std::map<std::string, double> read_summary(const std::string& path);
// Scalar numeric, or string, attributes of any group or dataset, e.g. "/parameters".
std::map<std::string, double> read_number_attributes(const std::string& path,
                                                     const std::string& object);
std::map<std::string, std::string> read_string_attributes(const std::string& path,
                                                          const std::string& object);
// A scalar string dataset, e.g. "/parameters/config_yaml".
std::string read_string_dataset(const std::string& path, const std::string& dataset);

// Trajectory elements under /particles/<group> ("grains": the trajectory, "snapshots": all
// particles at chosen times): "position", "velocity", "angular_velocity".
std::int64_t frame_count(const std::string& path, const std::string& element,
                         const std::string& group = "grains");
std::vector<Vec3> read_frame(const std::string& path, const std::string& element,
                             std::int64_t frame_index, const std::string& group = "grains");
std::vector<std::int64_t> read_frame_steps(const std::string& path, const std::string& element,
                                           const std::string& group = "grains");
std::vector<double> read_frame_times(const std::string& path, const std::string& element,
                                     const std::string& group = "grains");

// Time-independent per-particle data under /particles/<group>: "radius", "mass".
std::vector<double> read_particle_property(const std::string& path, const std::string& name,
                                           const std::string& group = "grains");
// An integer one, e.g. /particles/snapshots/body.
std::vector<std::int64_t> read_particle_integers(const std::string& path, const std::string& name,
                                                 const std::string& group);
// InputError unless /particles/<group> is consistent: position, velocity and angular_velocity
// values of one shape [frames][N][3], step and time of `frames` entries, radius (and for
// snapshots body) of N: a reader indexing them by the position's shape stays in bounds.
void check_trajectory_shapes(const std::string& path, const std::string& group);

// InputError unless /particles/<group>'s radius, frame times and position/velocity/
// angular_velocity values are all finite (read whole: a dump converts every frame anyway).
void check_trajectory_finite(const std::string& path, const std::string& group);

// Whether an object (group or dataset, absolute path) exists; InputError if the file does not
// open.
bool has_object(const std::string& path, const std::string& object);

}  // namespace vibro::io
