#include "io/h5_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "io/h5_handle.hpp"

namespace vibro::io {

namespace {

using h5::Handle;

// Everything the reader meets is somebody's input (a run file, a checkpoint): InputError.
template <class T>
T check(T result, const std::string& file, const std::string& operation) {
  return h5::check<InputError>(result, file, operation);
}

Handle open_file(const std::string& path) {
  h5::silence_error_printing();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("HDF5 file '" + path + "' does not exist or is not a regular file");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError("'" + path + "' is not an HDF5 file (corrupt or truncated?)");
  }
  return Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "open"), H5Fclose);
}

Handle open_dataset(hid_t file, const std::string& path, const std::string& name) {
  return Handle(check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), path,
                      "open dataset '" + name + "' (missing or unreadable)"),
                H5Dclose);
}

std::vector<hsize_t> extent(hid_t dataset, const std::string& path, const std::string& name) {
  const Handle space(check(H5Dget_space(dataset), path, "get dataspace of '" + name + "'"),
                     H5Sclose);
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), path, "get rank of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), path,
        "get extent of " + name);
  return dims;
}

template <class T>
std::vector<T> read_1d(hid_t file, const std::string& path, const std::string& name,
                       hid_t mem_type) {
  const Handle dataset = open_dataset(file, path, name);
  const std::vector<hsize_t> dims = extent(dataset.get(), path, name);
  if (dims.size() != 1) {
    throw InputError("HDF5 file '" + path + "': dataset '" + name + "' is not one-dimensional");
  }
  std::vector<T> data(dims[0]);
  if (!data.empty()) {
    check(H5Dread(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path,
          "read dataset '" + name + "'");
  }
  return data;
}

// Reads a scalar string from an attribute or dataset, fixed- or variable-length.
template <class ReadFn>
std::string read_string(hid_t file_type, const std::string& path, const std::string& what,
                        ReadFn read) {
  if (check(H5Tis_variable_str(file_type), path, "inspect " + what) > 0) {
    const Handle mem(check(H5Tcopy(H5T_C_S1), path, "create string type"), H5Tclose);
    check(H5Tset_size(mem.get(), H5T_VARIABLE), path, "size string type");
    char* text = nullptr;
    check(read(mem.get(), static_cast<void*>(&text)), path, "read " + what);
    std::string result = text != nullptr ? text : "";
    H5free_memory(text);
    return result;
  }
  const std::size_t size = H5Tget_size(file_type);
  const Handle mem(check(H5Tcopy(file_type), path, "copy string type"), H5Tclose);
  std::string buffer(size + 1, '\0');
  check(read(mem.get(), static_cast<void*>(buffer.data())), path, "read " + what);
  return buffer.substr(0, buffer.find('\0'));
}

// Attribute names of an object, in name order. Collected first and read afterwards so that no
// exception has to cross HDF5's C callback.
std::vector<std::string> attribute_names(hid_t object, const std::string& path,
                                         const std::string& name) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* attr_name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(attr_name);
    return 0;
  };
  check(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names), path,
        "list attributes of '" + name + "'");
  return names;
}

// Calls fn(attribute name, attribute id, type id, type class) for each scalar attribute.
template <class Fn>
void for_each_scalar_attribute(const std::string& path, const std::string& object, Fn fn) {
  const Handle file = open_file(path);
  const Handle obj(check(H5Oopen(file.get(), object.c_str(), H5P_DEFAULT), path,
                         "open '" + object + "' (missing or unreadable)"),
                   H5Oclose);
  for (const std::string& name : attribute_names(obj.get(), path, object)) {
    const Handle attr(check(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), path,
                            "open attribute '" + object + "@" + name + "'"),
                      H5Aclose);
    const Handle space(check(H5Aget_space(attr.get()), path, "get dataspace of " + name), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) continue;
    const Handle type(check(H5Aget_type(attr.get()), path, "get type of " + name), H5Tclose);
    fn(name, attr.get(), type.get(), H5Tget_class(type.get()));
  }
}

std::string element_dataset(const std::string& group, const std::string& element,
                            const char* part) {
  return "/particles/" + group + "/" + element + "/" + part;
}

}  // namespace

std::vector<double> read_observable(const std::string& path, const std::string& name) {
  const Handle file = open_file(path);
  return read_1d<double>(file.get(), path, "/observables/" + name + "/value", H5T_NATIVE_DOUBLE);
}

TimeSeries read_observable_series(const std::string& path, const std::string& name) {
  const Handle file = open_file(path);
  const std::string group = "/observables/" + name + "/";
  TimeSeries series;
  series.value = read_1d<double>(file.get(), path, group + "value", H5T_NATIVE_DOUBLE);
  series.step = read_1d<std::int64_t>(file.get(), path, group + "step", H5T_NATIVE_INT64);
  if (H5Lexists(file.get(), (group + "time").c_str(), H5P_DEFAULT) > 0) {
    series.time = read_1d<double>(file.get(), path, group + "time", H5T_NATIVE_DOUBLE);
  }
  H5Eclear2(H5E_DEFAULT);
  return series;
}

std::vector<std::string> observable_names(const std::string& path) {
  const Handle file = open_file(path);
  std::vector<std::string> names;
  if (check(H5Lexists(file.get(), "observables", H5P_DEFAULT), path, "look up /observables") <= 0) {
    return names;
  }
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check(H5Literate_by_name(file.get(), "observables", H5_INDEX_NAME, H5_ITER_INC, nullptr, collect,
                           &names, H5P_DEFAULT),
        path, "list /observables");
  std::sort(names.begin(), names.end());
  return names;
}

std::map<std::string, double> read_summary(const std::string& path) {
  return read_number_attributes(path, "/summary");
}

std::map<std::string, double> read_number_attributes(const std::string& path,
                                                     const std::string& object) {
  std::map<std::string, double> values;
  for_each_scalar_attribute(
      path, object, [&](const std::string& name, hid_t attr, hid_t, H5T_class_t type_class) {
        if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) return;
        double value = 0.0;
        check(H5Aread(attr, H5T_NATIVE_DOUBLE, &value), path, "read attribute '" + name + "'");
        values[name] = value;
      });
  return values;
}

std::map<std::string, std::string> read_string_attributes(const std::string& path,
                                                          const std::string& object) {
  std::map<std::string, std::string> values;
  for_each_scalar_attribute(
      path, object, [&](const std::string& name, hid_t attr, hid_t type, H5T_class_t type_class) {
        if (type_class != H5T_STRING) return;
        values[name] =
            read_string(type, path, "attribute '" + name + "'",
                        [attr](hid_t mem, void* buffer) { return H5Aread(attr, mem, buffer); });
      });
  return values;
}

std::string read_string_dataset(const std::string& path, const std::string& dataset_name) {
  const Handle file = open_file(path);
  const Handle dataset = open_dataset(file.get(), path, dataset_name);
  const Handle type(check(H5Dget_type(dataset.get()), path, "get type of " + dataset_name),
                    H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) {
    throw InputError("HDF5 file '" + path + "': dataset '" + dataset_name + "' is not a string");
  }
  const hid_t id = dataset.get();
  return read_string(type.get(), path, "dataset '" + dataset_name + "'",
                     [id](hid_t mem, void* buffer) {
                       return H5Dread(id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
                     });
}

std::int64_t frame_count(const std::string& path, const std::string& element,
                         const std::string& group) {
  const Handle file = open_file(path);
  const std::string name = element_dataset(group, element, "value");
  const Handle dataset = open_dataset(file.get(), path, name);
  return static_cast<std::int64_t>(extent(dataset.get(), path, name).at(0));
}

std::vector<Vec3> read_frame(const std::string& path, const std::string& element,
                             std::int64_t frame_index, const std::string& group) {
  const Handle file = open_file(path);
  const std::string name = element_dataset(group, element, "value");
  const Handle dataset = open_dataset(file.get(), path, name);
  const std::vector<hsize_t> dims = extent(dataset.get(), path, name);
  if (dims.size() != 3 || dims[2] != 3) {
    throw InputError("HDF5 file '" + path + "': dataset '" + name + "' is not [frames][N][3]");
  }
  if (frame_index < 0 || static_cast<hsize_t>(frame_index) >= dims[0]) {
    throw InputError("HDF5 file '" + path + "': frame " + std::to_string(frame_index) + " of '" +
                     name + "' out of range (" + std::to_string(dims[0]) + " frames)");
  }
  std::vector<Vec3> frame(dims[1]);
  if (frame.empty()) return frame;
  const Handle file_space(check(H5Dget_space(dataset.get()), path, "get dataspace"), H5Sclose);
  const std::array<hsize_t, 3> start{static_cast<hsize_t>(frame_index), 0, 0};
  const std::array<hsize_t, 3> count{1, dims[1], 3};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr),
        path, "select frame");
  const Handle mem_space(check(H5Screate_simple(3, count.data(), nullptr), path, "dataspace"),
                         H5Sclose);
  check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                frame.data()->data()),
        path, "read frame " + std::to_string(frame_index) + " of '" + name + "'");
  return frame;
}

std::vector<std::int64_t> read_frame_steps(const std::string& path, const std::string& element,
                                           const std::string& group) {
  const Handle file = open_file(path);
  return read_1d<std::int64_t>(file.get(), path, element_dataset(group, element, "step"),
                               H5T_NATIVE_INT64);
}

std::vector<double> read_frame_times(const std::string& path, const std::string& element,
                                     const std::string& group) {
  const Handle file = open_file(path);
  return read_1d<double>(file.get(), path, element_dataset(group, element, "time"),
                         H5T_NATIVE_DOUBLE);
}

std::vector<double> read_particle_property(const std::string& path, const std::string& name,
                                           const std::string& group) {
  const Handle file = open_file(path);
  return read_1d<double>(file.get(), path, "/particles/" + group + "/" + name, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> read_particle_integers(const std::string& path, const std::string& name,
                                                 const std::string& group) {
  const Handle file = open_file(path);
  return read_1d<std::int64_t>(file.get(), path, "/particles/" + group + "/" + name,
                               H5T_NATIVE_INT64);
}

bool has_object(const std::string& path, const std::string& object) {
  const Handle file = open_file(path);
  // Walk the path one link at a time: H5Lexists needs every parent to exist.
  std::string prefix;
  std::size_t start = 1;
  while (start <= object.size()) {
    const std::size_t end = std::min(object.find('/', start), object.size());
    prefix.push_back('/');
    prefix.append(object, start, end - start);
    if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    start = end + 1;
  }
  return true;
}

void check_trajectory_shapes(const std::string& path, const std::string& group) {
  const Handle file = open_file(path);
  const std::string where = "HDF5 file '" + path + "': ";
  auto dims_of = [&](const std::string& name) {
    const Handle dataset = open_dataset(file.get(), path, name);
    return extent(dataset.get(), path, name);
  };
  const std::string position = element_dataset(group, "position", "value");
  const std::vector<hsize_t> shape = dims_of(position);
  if (shape.size() != 3 || shape[2] != 3) {
    throw InputError(where + "dataset '" + position + "' is not [frames][N][3]");
  }
  for (const char* element : {"velocity", "angular_velocity"}) {
    const std::string name = element_dataset(group, element, "value");
    if (dims_of(name) != shape) {
      throw InputError(where + "dataset '" + name + "' does not have the shape of '" + position +
                       "' ([" + std::to_string(shape[0]) + "][" + std::to_string(shape[1]) +
                       "][3]); the file is inconsistent");
    }
  }
  auto require_length = [&](const std::string& name, hsize_t want, const char* of) {
    const std::vector<hsize_t> d = dims_of(name);
    if (d.size() != 1 || d[0] != want) {
      throw InputError(where + "dataset '" + name + "' has " +
                       (d.size() == 1 ? std::to_string(d[0]) : std::string("a non-1-D shape of")) +
                       " entries, expected " + std::to_string(want) + " (" + of + " of '" +
                       position + "'); the file is inconsistent");
    }
  };
  require_length(element_dataset(group, "position", "step"), shape[0], "the frames");
  require_length(element_dataset(group, "position", "time"), shape[0], "the frames");
  require_length("/particles/" + group + "/radius", shape[1], "the particles");
  if (group == "snapshots") require_length("/particles/snapshots/body", shape[1], "the particles");
}

void check_trajectory_finite(const std::string& path, const std::string& group) {
  const Handle file = open_file(path);
  std::vector<std::string> names = {"/particles/" + group + "/radius",
                                    element_dataset(group, "position", "time")};
  for (const char* element : {"position", "velocity", "angular_velocity"}) {
    names.push_back(element_dataset(group, element, "value"));
  }
  for (const std::string& name : names) {
    const Handle dataset = open_dataset(file.get(), path, name);
    const std::vector<hsize_t> dims = extent(dataset.get(), path, name);
    hsize_t count = 1;
    for (hsize_t d : dims) count *= d;
    if (count == 0) continue;
    std::vector<double> values(count);
    check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          path, "read '" + name + "' as numbers");
    for (hsize_t k = 0; k < count; ++k) {
      if (!std::isfinite(values[k])) {
        throw InputError("HDF5 file '" + path + "': dataset '" + name + "' holds " +
                         std::to_string(values[k]) + " at flat index " + std::to_string(k) +
                         ", expected finite numbers (a vibro run never writes them; the file "
                         "is corrupt)");
      }
    }
  }
}

}  // namespace vibro::io
