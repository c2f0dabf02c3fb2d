#include "io/h5md_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <optional>
#include <utility>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_write.hpp"

namespace vibro::io {

namespace {

using h5::check;
using h5::create_extendible;
using h5::Handle;
using h5::open_or_create_group;
using h5::set_double_attribute;
using h5::set_int64_attribute;
using h5::set_string_attribute;
using h5::string_type;
using h5::untimed_plist;
using h5::write_attribute;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as [N][3] doubles");

// A trajectory chunk stays below HDF5's default 1 MiB per-dataset chunk cache, so frames appended
// one by one into a partly filled chunk are gathered in memory, not read back from disk.
constexpr hsize_t kTargetFrameChunkBytes = 256 * 1024;
constexpr hsize_t kMaxFramesPerChunk = 1024;
constexpr hsize_t kStepTimeChunk = 1024;

// The value/step/time datasets of one time-dependent H5MD element.
struct ElementDatasets {
  Handle value, step, time;
};

ElementDatasets create_element(hid_t group, hid_t value_type, const std::vector<hsize_t>& tail,
                               hsize_t chunk_rows, hsize_t step_chunk, const std::string& file) {
  ElementDatasets element;
  element.value = create_extendible(group, "value", value_type, tail, chunk_rows, file);
  element.step = create_extendible(group, "step", H5T_STD_I64LE, {}, step_chunk, file);
  element.time = create_extendible(group, "time", H5T_IEEE_F64LE, {}, step_chunk, file);
  set_string_attribute(element.time.get(), "unit", "s", file);
  return element;
}

// The particles of one /particles/<name> group of the trajectory: their indices in a frame.
struct TrajectoryGroup {
  std::string name;
  std::vector<std::size_t> members;
  bool all = false;              // every particle in frame order (no gathering needed)
  std::array<Handle, 3> values;  // position, velocity, angular_velocity
};

// Each name's unit as a string attribute of `parent`/units.
void write_units(hid_t parent, const std::map<std::string, std::string>& units,
                 const std::string& file) {
  if (units.empty()) return;
  const Handle group = open_or_create_group(parent, "units", file);
  for (const auto& [name, unit] : units) set_string_attribute(group.get(), name, unit, file);
}

struct ObservableSeries {
  ElementDatasets datasets;
  std::vector<std::int64_t> steps;
  std::vector<double> times, values;
  std::optional<std::int64_t> last_step;
};

}  // namespace

struct H5mdWriter::Impl {
  std::string final_path;
  PartialFileGuard partial;  // declared before the handles: removes the file after they close
  Handle file;
  std::optional<std::size_t> n_particles;
  bool static_written = false;
  // The trajectory's particle groups: grains, then each body with members. Empty until the
  // static data or the first frame fixes them.
  std::vector<TrajectoryGroup> groups;
  Handle frame_step, frame_time;  // shared by every element of every group through hard links
  std::vector<Vec3> gather;       // one group's rows of a frame
  hsize_t frames = 0;
  std::int64_t last_frame_step = 0;
  std::map<std::string, ObservableSeries> observables;  // ordered: flush order is deterministic
  std::map<std::string, std::string> observable_units;
  // Snapshots (all particles at chosen times) and the scalars sampled with them.
  std::optional<std::size_t> snapshot_particles;
  std::array<Handle, 3> snapshot_values;
  Handle snapshot_step, snapshot_time;
  hsize_t snapshots = 0;
  std::int64_t last_snapshot_step = 0;
  std::map<std::string, Handle> snapshot_scalars;
  std::optional<Provenance> provenance;
  bool closed = false;

  Impl(const std::string& path, const std::string& creator, const std::string& creator_version,
       const std::string& author)
      : final_path((check_output_path_writable(path), path)), partial(partial_path_for(path)) {
    h5::silence_error_printing();
    const Handle fcpl = untimed_plist(H5P_FILE_CREATE, path);  // for the root group
    const Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), path, "create property list"), H5Pclose);
    // SEMI: closing fails while an object is still open, instead of silently deferring the close
    // (and the final flush) until after the rename.
    check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), path, "set close degree");
    file = Handle(check(H5Fcreate(partial.path().c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                        path, "create '" + partial.path() + "'"),
                  H5Fclose);
    const Handle h5md = open_or_create_group(file.get(), "h5md", path);
    h5::set_int_array_attribute(h5md.get(), "version", {1, 1}, path);
    const Handle author_group = open_or_create_group(h5md.get(), "author", path);
    set_string_attribute(author_group.get(), "name", author, path);
    const Handle creator_group = open_or_create_group(h5md.get(), "creator", path);
    set_string_attribute(creator_group.get(), "name", creator, path);
    set_string_attribute(creator_group.get(), "version", creator_version, path);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  ~Impl() {
    if (!closed) close_objects();  // then `partial` removes the file
  }

  void require_open(const char* operation) const {
    if (closed) {
      throw RuntimeFailure("HDF5 file '" + final_path + "': " + operation + " after finalize()");
    }
  }

  // Closes every dataset, then the file. Returns false if any close failed.
  bool close_objects() noexcept {
    bool ok = true;
    for (auto& [name, series] : observables) {
      ok = series.datasets.value.close() && ok;
      ok = series.datasets.step.close() && ok;
      ok = series.datasets.time.close() && ok;
    }
    for (auto& group : groups) {
      for (auto& value : group.values) ok = value.close() && ok;
    }
    for (auto& value : snapshot_values) ok = value.close() && ok;
    for (auto& [name, value] : snapshot_scalars) ok = value.close() && ok;
    ok = snapshot_step.close() && ok;
    ok = snapshot_time.close() && ok;
    ok = frame_step.close() && ok;
    ok = frame_time.close() && ok;
    ok = file.close() && ok;
    closed = true;
    return ok;
  }

  void fix_particle_count(std::size_t n, const char* what) {
    if (!n_particles) {
      n_particles = n;
    } else if (*n_particles != n) {
      throw RuntimeFailure("HDF5 file '" + final_path + "': " + what + " has " + std::to_string(n) +
                           " particles, earlier data had " + std::to_string(*n_particles));
    }
  }

  // /particles/<name> with the box H5MD requires in every particles subgroup.
  Handle particles_group(const char* name) {
    const Handle particles = open_or_create_group(file.get(), "particles", final_path);
    const bool existed = check(H5Lexists(particles.get(), name, H5P_DEFAULT), final_path,
                               "look up " + std::string(name)) > 0;
    Handle grains = open_or_create_group(particles.get(), name, final_path);
    if (!existed) {
      const Handle box = open_or_create_group(grains.get(), "box", final_path);
      set_int64_attribute(box.get(), "dimension", 3, final_path);
      // Walls bound the grains; nothing is periodic.
      const char boundary[3][5] = {"none", "none", "none"};
      const hsize_t three = 3;
      const Handle space(check(H5Screate_simple(1, &three, nullptr), final_path, "dataspace"),
                         H5Sclose);
      const Handle type = string_type(4, final_path);
      write_attribute(box.get(), "boundary", type.get(), type.get(), space.get(), boundary,
                      final_path);
    }
    return grains;
  }

  // One group holding every particle, when no static data chose the groups.
  void default_groups(std::size_t n) {
    TrajectoryGroup all;
    all.name = "grains";
    all.all = true;
    all.members.resize(n);
    for (std::size_t i = 0; i < n; ++i) all.members[i] = i;
    groups.push_back(std::move(all));
  }

  void create_trajectory() {
    std::string owner;  // the position element whose step and time the others link to
    for (auto& group : groups) {
      create_trajectory_in(group.name.c_str(), group.members.size(), group.values,
                           owner.empty() ? &frame_step : nullptr,
                           owner.empty() ? &frame_time : nullptr, owner);
      if (owner.empty()) owner = "/particles/" + group.name + "/position";
    }
  }

  // The position/velocity/angular_velocity elements of /particles/<group>. Their step and time
  // are those of `owner` (a position element's path) through hard links, or new datasets
  // returned in step_out/time_out when `owner` is empty.
  void create_trajectory_in(const char* group_name, std::size_t n, std::array<Handle, 3>& values,
                            Handle* step_out, Handle* time_out, const std::string& owner = "") {
    const Handle grains = particles_group(group_name);
    const hsize_t row_bytes = std::max<hsize_t>(1, n * sizeof(Vec3));
    const hsize_t chunk_rows =
        std::clamp<hsize_t>(kTargetFrameChunkBytes / row_bytes, 1, kMaxFramesPerChunk);
    const std::array<const char*, 3> names = {"position", "velocity", "angular_velocity"};
    const std::array<const char*, 3> units = {"m", "m s-1", "rad s-1"};
    std::string link_from = owner;
    for (std::size_t e = 0; e < names.size(); ++e) {
      Handle group = open_or_create_group(grains.get(), names[e], final_path);
      if (link_from.empty()) {
        ElementDatasets element = create_element(group.get(), H5T_IEEE_F64LE, {n, 3}, chunk_rows,
                                                 kStepTimeChunk, final_path);
        values[e] = std::move(element.value);
        *step_out = std::move(element.step);
        *time_out = std::move(element.time);
        link_from = std::string("/particles/") + group_name + "/" + names[e];
      } else {
        // Sampled at the same times: H5MD lets step and time be hard links to position's.
        values[e] =
            create_extendible(group.get(), "value", H5T_IEEE_F64LE, {n, 3}, chunk_rows, final_path);
        for (const char* axis : {"step", "time"}) {
          check(H5Lcreate_hard(file.get(), (link_from + "/" + axis).c_str(), group.get(), axis,
                               H5P_DEFAULT, H5P_DEFAULT),
                final_path, std::string("link ") + group_name + "/" + names[e] + "/" + axis);
        }
      }
      set_string_attribute(values[e].get(), "unit", units[e], final_path);
    }
  }

  ObservableSeries& observable(const std::string& name) {
    const auto found = observables.find(name);
    if (found != observables.end()) return found->second;
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
      throw RuntimeFailure("HDF5 file '" + final_path + "': bad observable name '" + name + "'");
    }
    const Handle all = open_or_create_group(file.get(), "observables", final_path);
    const Handle group = open_or_create_group(all.get(), name, final_path);
    ObservableSeries series;
    series.datasets = create_element(group.get(), H5T_IEEE_F64LE, {}, kObservableChunk,
                                     kObservableChunk, final_path);
    const auto unit = observable_units.find(name);
    if (unit != observable_units.end()) {
      set_string_attribute(series.datasets.value.get(), "unit", unit->second, final_path);
    }
    series.steps.reserve(kObservableChunk);
    series.times.reserve(kObservableChunk);
    series.values.reserve(kObservableChunk);
    return observables.emplace(name, std::move(series)).first->second;
  }

  void flush_series(const std::string& name, ObservableSeries& series) {
    const hsize_t rows = series.steps.size();
    const std::string what = "observable " + name;
    h5::append_rows(series.datasets.value, rows, H5T_NATIVE_DOUBLE, series.values.data(),
                    final_path, what + "/value");
    h5::append_rows(series.datasets.step, rows, H5T_NATIVE_INT64, series.steps.data(), final_path,
                    what + "/step");
    h5::append_rows(series.datasets.time, rows, H5T_NATIVE_DOUBLE, series.times.data(), final_path,
                    what + "/time");
    series.steps.clear();
    series.times.clear();
    series.values.clear();
  }

  void flush_observables() {
    for (auto& [name, series] : observables) flush_series(name, series);
  }

  void write_provenance_group(const Provenance& p) {
    const Handle group = open_or_create_group(file.get(), "provenance", final_path);
    const hid_t g = group.get();
    set_string_attribute(g, "git_describe", p.git_describe, final_path);
    set_string_attribute(g, "compiler", p.compiler, final_path);
    set_string_attribute(g, "build_flags", p.build_flags, final_path);
    set_int64_attribute(g, "dirty", p.dirty ? 1 : 0, final_path);
    set_int64_attribute(g, "threads", p.threads, final_path);
    set_double_attribute(g, "wall_time_s", p.wall_time_s, final_path);
    set_string_attribute(g, "hostname", p.hostname, final_path);
    set_string_attribute(g, "start_time_utc", p.start_time_utc, final_path);
    set_int64_attribute(g, "resumed_from_step", p.resumed_from_step, final_path);
    for (const auto& [name, digest] : p.input_digests) {
      set_string_attribute(g, name, digest, final_path);
    }
  }
};

H5mdWriter::H5mdWriter(const std::string& final_path, const std::string& creator,
                       const std::string& creator_version, const std::string& author)
    : impl_(std::make_unique<Impl>(final_path, creator, creator_version, author)) {}

H5mdWriter::H5mdWriter(H5mdWriter&&) noexcept = default;
H5mdWriter& H5mdWriter::operator=(H5mdWriter&&) noexcept = default;
H5mdWriter::~H5mdWriter() = default;

void H5mdWriter::write_parameters(const std::string& yaml_text,
                                  const std::map<std::string, std::string>& string_attrs,
                                  const std::map<std::string, double>& number_attrs,
                                  const std::map<std::string, std::int64_t>& integer_attrs,
                                  const std::map<std::string, std::string>& units) {
  Impl& m = *impl_;
  m.require_open("write_parameters");
  const std::string& file = m.final_path;
  const Handle group = open_or_create_group(m.file.get(), "parameters", file);
  for (const auto& [name, value] : string_attrs)
    set_string_attribute(group.get(), name, value, file);
  for (const auto& [name, value] : number_attrs)
    set_double_attribute(group.get(), name, value, file);
  for (const auto& [name, value] : integer_attrs)
    set_int64_attribute(group.get(), name, value, file);
  write_units(group.get(), units, file);
  if (check(H5Lexists(group.get(), "config_yaml", H5P_DEFAULT), file, "look up config_yaml") > 0) {
    check(H5Ldelete(group.get(), "config_yaml", H5P_DEFAULT), file, "replace config_yaml");
  }
  const Handle type = string_type(yaml_text.size(), file);
  const Handle space = h5::scalar_space(file);
  const Handle dcpl = untimed_plist(H5P_DATASET_CREATE, file);
  const Handle dataset(check(H5Dcreate2(group.get(), "config_yaml", type.get(), space.get(),
                                        H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                             file, "create dataset /parameters/config_yaml"),
                       H5Dclose);
  check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, yaml_text.c_str()), file,
        "write dataset /parameters/config_yaml");
}

void H5mdWriter::append_frame(std::int64_t step, double time_s, const std::vector<Vec3>& position,
                              const std::vector<Vec3>& velocity,
                              const std::vector<Vec3>& angular_velocity) {
  Impl& m = *impl_;
  m.require_open("append_frame");
  const std::size_t n = position.size();
  if (velocity.size() != n || angular_velocity.size() != n) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': frame at step " + std::to_string(step) +
                         " has arrays of different lengths");
  }
  if (m.frames > 0 && step <= m.last_frame_step) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': frame step " + std::to_string(step) +
                         " does not follow step " + std::to_string(m.last_frame_step));
  }
  m.fix_particle_count(n, "frame");
  if (m.groups.empty()) m.default_groups(n);
  if (!m.frame_step.valid()) m.create_trajectory();
  const std::array<const std::vector<Vec3>*, 3> arrays = {&position, &velocity, &angular_velocity};
  for (auto& group : m.groups) {
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      const Vec3* rows = arrays[e]->data();
      if (!group.all) {
        m.gather.resize(group.members.size());
        for (std::size_t k = 0; k < group.members.size(); ++k) {
          m.gather[k] = (*arrays[e])[group.members[k]];
        }
        rows = m.gather.data();
      }
      h5::append_rows(group.values[e], 1, H5T_NATIVE_DOUBLE, rows, m.final_path,
                      "frame value of " + group.name);
    }
  }
  h5::append_rows(m.frame_step, 1, H5T_NATIVE_INT64, &step, m.final_path, "frame step");
  h5::append_rows(m.frame_time, 1, H5T_NATIVE_DOUBLE, &time_s, m.final_path, "frame time");
  ++m.frames;
  m.last_frame_step = step;
}

std::int64_t particle_species(std::int64_t body, const std::vector<std::string>& body_names) {
  if (body < 0) return 1;
  const std::size_t k = static_cast<std::size_t>(body);
  if (k < body_names.size() && body_names[k] == "vane") return 2;
  if (k < body_names.size() && body_names[k] == "lid") return 3;
  return 4 + body;
}

void H5mdWriter::write_static_particle_data(const std::vector<double>& radius_m,
                                            const std::vector<double>& mass_kg,
                                            const std::vector<std::int64_t>& body,
                                            const std::vector<std::string>& body_names) {
  Impl& m = *impl_;
  m.require_open("write_static_particle_data");
  if (m.static_written || m.frames > 0) {
    throw RuntimeFailure("HDF5 file '" + m.final_path +
                         "': radius and mass written twice or after the first frame");
  }
  const std::size_t n = radius_m.size();
  if (mass_kg.size() != n || (!body.empty() && body.size() != n)) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': " + std::to_string(n) + " radii but " +
                         std::to_string(mass_kg.size()) + " masses and " +
                         std::to_string(body.size()) + " body indices");
  }
  m.fix_particle_count(n, "radius/mass");
  if (body.empty()) {
    m.default_groups(n);
  } else {
    // Free grains first, then each body that has members, in the order of body_names.
    std::vector<TrajectoryGroup> by_body(body_names.size() + 1);
    by_body[0].name = "grains";
    for (std::size_t k = 0; k < body_names.size(); ++k) {
      const std::string& name = body_names[k];
      if (name.empty() || name == "grains" || name == "snapshots" ||
          name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
        throw RuntimeFailure("HDF5 file '" + m.final_path + "': body name '" + name +
                             "' cannot name a particles group");
      }
      by_body[k + 1].name = name;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (body[i] < -1 || body[i] >= static_cast<std::int64_t>(body_names.size())) {
        throw RuntimeFailure("HDF5 file '" + m.final_path + "': particle " + std::to_string(i) +
                             " has body index " + std::to_string(body[i]) + " of " +
                             std::to_string(body_names.size()) + " bodies");
      }
      by_body[static_cast<std::size_t>(body[i] + 1)].members.push_back(i);
    }
    for (auto& group : by_body) {
      if (!group.members.empty()) {
        group.all = group.members.size() == n;
        m.groups.push_back(std::move(group));
      }
    }
    if (m.groups.empty()) m.default_groups(0);
  }
  for (const auto& group : m.groups) {
    const Handle h5_group = m.particles_group(group.name.c_str());
    std::vector<double> r, mass;
    std::vector<std::int64_t> species, id;
    for (std::size_t i : group.members) {
      r.push_back(radius_m[i]);
      mass.push_back(mass_kg[i]);
      species.push_back(particle_species(body.empty() ? -1 : body[i], body_names));
      id.push_back(static_cast<std::int64_t>(i) + 1);
    }
    h5::write_fixed_doubles(h5_group.get(), "radius", r, "m", m.final_path);
    h5::write_fixed_doubles(h5_group.get(), "mass", mass, "kg", m.final_path);
    h5::write_fixed_int64s(h5_group.get(), "species", species, m.final_path);
    h5::write_fixed_int64s(h5_group.get(), "id", id, m.final_path);
  }
  m.static_written = true;
}

void H5mdWriter::write_snapshot_static(const std::vector<double>& radius_m,
                                       const std::vector<double>& mass_kg,
                                       const std::vector<std::int64_t>& body,
                                       const std::vector<std::string>& body_names) {
  Impl& m = *impl_;
  m.require_open("write_snapshot_static");
  if (m.snapshot_particles) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': snapshot radii written twice");
  }
  if (radius_m.size() != mass_kg.size() || radius_m.size() != body.size()) {
    throw RuntimeFailure("HDF5 file '" + m.final_path +
                         "': snapshot radius, mass and body arrays differ in length");
  }
  m.snapshot_particles = radius_m.size();
  const Handle group = m.particles_group("snapshots");
  h5::write_fixed_doubles(group.get(), "radius", radius_m, "m", m.final_path);
  h5::write_fixed_doubles(group.get(), "mass", mass_kg, "kg", m.final_path);
  const hsize_t n = body.size();
  const Handle space(check(H5Screate_simple(1, &n, nullptr), m.final_path, "dataspace"), H5Sclose);
  const Handle dcpl = untimed_plist(H5P_DATASET_CREATE, m.final_path);
  const Handle dataset(check(H5Dcreate2(group.get(), "body", H5T_STD_I64LE, space.get(),
                                        H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                             m.final_path, "create dataset /particles/snapshots/body"),
                       H5Dclose);
  if (n > 0) {
    check(H5Dwrite(dataset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, body.data()),
          m.final_path, "write dataset /particles/snapshots/body");
  }
  std::vector<std::int64_t> species(n), id(n);
  for (std::size_t i = 0; i < n; ++i) {
    species[i] = particle_species(body[i], body_names);
    id[i] = static_cast<std::int64_t>(i) + 1;
  }
  h5::write_fixed_int64s(group.get(), "species", species, m.final_path);
  h5::write_fixed_int64s(group.get(), "id", id, m.final_path);
  // The body names as one fixed-length string array attribute `names`.
  std::size_t longest = 1;
  for (const auto& name : body_names) longest = std::max(longest, name.size());
  std::vector<char> packed(std::max<std::size_t>(1, body_names.size()) * (longest + 1), '\0');
  for (std::size_t k = 0; k < body_names.size(); ++k) {
    std::copy(body_names[k].begin(), body_names[k].end(), packed.begin() + k * (longest + 1));
  }
  const hsize_t names = body_names.size();
  const Handle name_space(check(H5Screate_simple(1, &names, nullptr), m.final_path, "dataspace"),
                          H5Sclose);
  const Handle type = string_type(longest, m.final_path);
  write_attribute(dataset.get(), "names", type.get(), type.get(), name_space.get(), packed.data(),
                  m.final_path);
}

void H5mdWriter::append_snapshot(std::int64_t step, double time_s,
                                 const std::vector<Vec3>& position,
                                 const std::vector<Vec3>& velocity,
                                 const std::vector<Vec3>& angular_velocity,
                                 const std::vector<SnapshotScalar>& scalars) {
  Impl& m = *impl_;
  m.require_open("append_snapshot");
  const std::size_t n = position.size();
  if (!m.snapshot_particles || *m.snapshot_particles != n || velocity.size() != n ||
      angular_velocity.size() != n) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': snapshot at step " +
                         std::to_string(step) +
                         " does not match the particles of write_snapshot_static");
  }
  if (m.snapshots > 0 && step <= m.last_snapshot_step) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': snapshot step " + std::to_string(step) +
                         " does not follow step " + std::to_string(m.last_snapshot_step));
  }
  if (!m.snapshot_step.valid()) {
    m.create_trajectory_in("snapshots", n, m.snapshot_values, &m.snapshot_step, &m.snapshot_time);
  }
  const std::array<const std::vector<Vec3>*, 3> arrays = {&position, &velocity, &angular_velocity};
  for (std::size_t e = 0; e < arrays.size(); ++e) {
    h5::append_rows(m.snapshot_values[e], 1, H5T_NATIVE_DOUBLE, arrays[e]->data(), m.final_path,
                    "snapshot value");
  }
  h5::append_rows(m.snapshot_step, 1, H5T_NATIVE_INT64, &step, m.final_path, "snapshot step");
  h5::append_rows(m.snapshot_time, 1, H5T_NATIVE_DOUBLE, &time_s, m.final_path, "snapshot time");
  for (const auto& s : scalars) {
    auto found = m.snapshot_scalars.find(s.name);
    if (found == m.snapshot_scalars.end()) {
      if (m.snapshots > 0 || s.name.empty() || s.name.find('/') != std::string::npos) {
        throw RuntimeFailure("HDF5 file '" + m.final_path + "': snapshot scalar '" + s.name +
                             "' is new or badly named at step " + std::to_string(step));
      }
      const Handle all = open_or_create_group(m.file.get(), "observables", m.final_path);
      const Handle snaps = open_or_create_group(all.get(), "snapshots", m.final_path);
      const Handle group = open_or_create_group(snaps.get(), s.name, m.final_path);
      Handle value = h5::create_extendible(group.get(), "value", H5T_IEEE_F64LE, {}, kStepTimeChunk,
                                           m.final_path);
      set_string_attribute(value.get(), "unit", s.unit, m.final_path);
      // Sampled with the particles: step and time are hard links to theirs (H5MD allows it).
      const Handle position_group =
          h5::open_or_create_group(m.particles_group("snapshots").get(), "position", m.final_path);
      for (const char* axis : {"step", "time"}) {
        check(
            H5Lcreate_hard(position_group.get(), axis, group.get(), axis, H5P_DEFAULT, H5P_DEFAULT),
            m.final_path, "link snapshot scalar " + s.name + "/" + axis);
      }
      found = m.snapshot_scalars.emplace(s.name, std::move(value)).first;
    }
    h5::append_rows(found->second, 1, H5T_NATIVE_DOUBLE, &s.value, m.final_path,
                    "snapshot scalar " + s.name);
  }
  if (m.snapshots > 0 && scalars.size() != m.snapshot_scalars.size()) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': snapshot at step " +
                         std::to_string(step) + " has " + std::to_string(scalars.size()) +
                         " scalars, earlier ones " + std::to_string(m.snapshot_scalars.size()));
  }
  ++m.snapshots;
  m.last_snapshot_step = step;
}

void H5mdWriter::append_observable(const std::string& name, std::int64_t step, double time_s,
                                   double value) {
  Impl& m = *impl_;
  m.require_open("append_observable");
  ObservableSeries& series = m.observable(name);
  if (series.last_step && step <= *series.last_step) {
    throw RuntimeFailure("HDF5 file '" + m.final_path + "': observable '" + name + "' step " +
                         std::to_string(step) + " does not follow step " +
                         std::to_string(*series.last_step));
  }
  series.steps.push_back(step);
  series.times.push_back(time_s);
  series.values.push_back(value);
  series.last_step = step;
  if (series.steps.size() >= kObservableChunk) m.flush_series(name, series);
}

void H5mdWriter::set_observable_units(const std::map<std::string, std::string>& units) {
  Impl& m = *impl_;
  m.require_open("set_observable_units");
  for (const auto& [name, unit] : units) {
    m.observable_units[name] = unit;
    const auto found = m.observables.find(name);
    if (found != m.observables.end()) {
      set_string_attribute(found->second.datasets.value.get(), "unit", unit, m.final_path);
    }
  }
}

void H5mdWriter::write_summary(const std::map<std::string, double>& values,
                               const std::map<std::string, std::string>& strings,
                               const std::map<std::string, std::string>& units) {
  Impl& m = *impl_;
  m.require_open("write_summary");
  const Handle group = open_or_create_group(m.file.get(), "summary", m.final_path);
  for (const auto& [name, value] : values) {
    set_double_attribute(group.get(), name, value, m.final_path);
  }
  for (const auto& [name, value] : strings) {
    set_string_attribute(group.get(), name, value, m.final_path);
  }
  write_units(group.get(), units, m.final_path);
}

void H5mdWriter::write_provenance(const Provenance& provenance) {
  impl_->require_open("write_provenance");
  impl_->provenance = provenance;
}

void H5mdWriter::flush() {
  Impl& m = *impl_;
  m.require_open("flush");
  m.flush_observables();
  check(H5Fflush(m.file.get(), H5F_SCOPE_LOCAL), m.final_path, "flush");
}

void H5mdWriter::finalize() {
  Impl& m = *impl_;
  m.require_open("finalize");
  m.flush_observables();
  if (m.provenance) m.write_provenance_group(*m.provenance);
  if (!m.close_objects()) throw RuntimeFailure(h5::failure_message(m.final_path, "close"));
  commit_partial(m.partial.path(), m.final_path);
  m.partial.release();
}

const std::string& H5mdWriter::final_path() const { return impl_->final_path; }
const std::string& H5mdWriter::partial_path() const { return impl_->partial.path(); }

}  // namespace vibro::io
