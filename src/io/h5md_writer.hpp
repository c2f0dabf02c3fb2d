#pragma once
// The DEM run's output file in the H5MD 1.1 layout (docs/architecture.md, "Output file"):
//   /h5md                      version = [1, 1]; author/name; creator/{name, version}
//   /particles/grains/box      dimension = 3, boundary = [none, none, none] (walls, no periodicity)
//   /particles/grains/{position,velocity,angular_velocity}/{value [frames][N][3], step, time}
//   /particles/grains/{radius,mass} [N], {species,id} [N] int64
//   /particles/<body>/...      the same for the members of each body (vane, lid), sampled with
//                              the grains (step and time are hard links to the grains')
//   /particles/snapshots/...   full frames at chosen times (append_snapshot)
//   /observables/<name>/{value, step, time}, value@unit
//   /parameters, /summary, /provenance   attributes (+ /parameters/config_yaml); the units of
//                              the numeric ones of /parameters and /summary are the string
//                              attributes of the same name in /parameters/units, /summary/units
// The file is written as `<path>.partial` and renamed by finalize(); without finalize() the
// destructor removes it. Objects carry no timestamps, so equal calls give byte-identical files.
// Not thread-safe (nor is the serial HDF5 library): call from one thread.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace vibro::io {

// The H5MD `species` of a particle, also its LAMMPS dump `type`: 1 for a free grain (body -1),
// 2 for a member of a body named "vane", 3 for "lid", 4 + k for any other body k.
std::int64_t particle_species(std::int64_t body, const std::vector<std::string>& body_names);

// One scalar of a snapshot besides the particles (a body's coordinate or velocity), written to
// /observables/snapshots/<name> at the snapshot's step.
struct SnapshotScalar {
  std::string name;
  std::string unit;
  double value = 0.0;
};

// How a run was made; written to /provenance as attributes.
struct Provenance {
  std::string git_describe;
  std::string compiler;
  std::string build_flags;
  bool dirty = false;
  int threads = 1;
  double wall_time_s = 0.0;
  std::string hostname;
  std::string start_time_utc;
  std::int64_t resumed_from_step = -1;  // the checkpoint's step for a resumed run, else -1
  // The inputs the run is pinned to, by content: attribute name (config_sha256, packing_sha256,
  // packing_sidecar_sha256, particles_sha256) -> lower-case hex SHA-256. Only those the run read.
  std::map<std::string, std::string> input_digests;
};

class H5mdWriter {
 public:
  // Creates `final_path + ".partial"` (truncating). Throws InputError naming the path, before
  // creating anything, if the directory does not exist or is not writable; RuntimeFailure if
  // HDF5 cannot create the file. `author` fills the /h5md/author/name attribute H5MD requires.
  H5mdWriter(const std::string& final_path, const std::string& creator,
             const std::string& creator_version, const std::string& author = "unknown");
  // A moved-from writer may only be destroyed or assigned to.
  H5mdWriter(H5mdWriter&&) noexcept;
  H5mdWriter& operator=(H5mdWriter&&) noexcept;
  H5mdWriter(const H5mdWriter&) = delete;
  H5mdWriter& operator=(const H5mdWriter&) = delete;
  // If finalize() did not complete: closes and removes the .partial file.
  ~H5mdWriter();

  // /parameters: the resolved config as attributes, and its YAML text as the string dataset
  // /parameters/config_yaml. A second call replaces attributes of the same name.
  // `units` maps a numeric attribute's name to its unit, written as /parameters/units@<name>.
  void write_parameters(const std::string& yaml_text,
                        const std::map<std::string, std::string>& string_attrs,
                        const std::map<std::string, double>& number_attrs,
                        const std::map<std::string, std::int64_t>& integer_attrs = {},
                        const std::map<std::string, std::string>& units = {});

  // One trajectory frame of every particle. N is fixed by the first call (or by
  // write_static_particle_data); a different N, or a step not greater than the previous frame's,
  // throws RuntimeFailure. The particles go to the groups that write_static_particle_data chose
  // (all to /particles/grains without it). Written straight to the file (HDF5 caches the partly
  // filled chunk).
  void append_frame(std::int64_t step, double time_s, const std::vector<Vec3>& position,
                    const std::vector<Vec3>& velocity, const std::vector<Vec3>& angular_velocity);

  // Time-independent per-particle data: radius [m], mass [kg], species and id (1-based index
  // in the frame's particle order), for N particles. `body` (empty: every particle is a free
  // grain) gives each particle's body (-1: a free grain, else an index into `body_names`);
  // frames then put the free grains in /particles/grains and the members of body k in
  // /particles/<body_names[k]> (a name must be a plain word other than grains and snapshots).
  // Call at most once, before the first frame.
  void write_static_particle_data(const std::vector<double>& radius_m,
                                  const std::vector<double>& mass_kg,
                                  const std::vector<std::int64_t>& body = {},
                                  const std::vector<std::string>& body_names = {});

  // Snapshots: full frames of every particle (free grains and body members) at chosen times,
  //   /particles/snapshots/{position,velocity,angular_velocity}/{value [S][N][3], step, time}
  //   /particles/snapshots/{radius,mass} [N], /particles/snapshots/body [N] (int64: -1 for a
  //   free grain, else an index into its attribute `names`), {species,id} [N] int64
  //   /observables/snapshots/<scalar>/{value [S], step, time}.
  // write_snapshot_static once, before the first append_snapshot; steps must increase.
  void write_snapshot_static(const std::vector<double>& radius_m,
                             const std::vector<double>& mass_kg,
                             const std::vector<std::int64_t>& body,
                             const std::vector<std::string>& body_names);
  void append_snapshot(std::int64_t step, double time_s, const std::vector<Vec3>& position,
                       const std::vector<Vec3>& velocity, const std::vector<Vec3>& angular_velocity,
                       const std::vector<SnapshotScalar>& scalars);

  // The `unit` attribute of each named series' value (UDUNITS-style text, "1" for a count).
  // Applies to series created later and to existing ones; call before the first sample so that
  // a spooled and a direct run write the same bytes.
  void set_observable_units(const std::map<std::string, std::string>& units);

  // One sample of the scalar series /observables/<name>. Buffered in memory and written one
  // chunk (kObservableChunk samples) at a time; flush() or finalize() writes the rest. `name`
  // must be non-empty without '/'; steps of one series must increase.
  void append_observable(const std::string& name, std::int64_t step, double time_s, double value);

  // /summary attributes; a later call adds to or replaces earlier values. `units` maps a value's
  // name to its unit, written as /summary/units@<name>.
  void write_summary(const std::map<std::string, double>& values,
                     const std::map<std::string, std::string>& strings = {},
                     const std::map<std::string, std::string>& units = {});

  // Kept and written by finalize(), after all data, so that its run-dependent strings (host,
  // wall time) cannot shift the position of anything else in the file.
  void write_provenance(const Provenance& provenance);

  // Writes buffered observables and flushes HDF5's caches to the .partial file (for checkpoints).
  void flush();

  // Flushes everything, closes the file and renames .partial onto the final path. Nothing may be
  // written afterwards. On failure throws RuntimeFailure and the destructor removes the partial.
  void finalize();

  const std::string& final_path() const;
  const std::string& partial_path() const;

  // Samples per observable buffered before a write; also the chunk length of those datasets.
  static constexpr std::size_t kObservableChunk = 4096;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vibro::io
