#include "io/h5_write.hpp"

#include <algorithm>
#include <array>

#include "core/errors.hpp"

namespace vibro::io::h5 {

Handle untimed_plist(hid_t plist_class, const std::string& file) {
  Handle plist(check(H5Pcreate(plist_class), file, "create property list"), H5Pclose);
  check(H5Pset_obj_track_times(plist.get(), 0), file, "switch off object time tracking");
  return plist;
}

Handle open_or_create_group(hid_t parent, const std::string& name, const std::string& file) {
  if (check(H5Lexists(parent, name.c_str(), H5P_DEFAULT), file, "look up group " + name) > 0) {
    return Handle(check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), file, "open group " + name),
                  H5Gclose);
  }
  const Handle gcpl = untimed_plist(H5P_GROUP_CREATE, file);
  return Handle(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), file,
                      "create group " + name),
                H5Gclose);
}

Handle string_type(std::size_t length, const std::string& file) {
  Handle type(check(H5Tcopy(H5T_C_S1), file, "create string type"), H5Tclose);
  check(H5Tset_size(type.get(), length + 1), file, "size string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, "set string character set");
  return type;
}

void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t mem_type,
                     hid_t space, const void* data, const std::string& file) {
  const std::string what = "attribute '" + name + "'";
  if (check(H5Aexists(object, name.c_str()), file, "look up " + what) > 0) {
    check(H5Adelete(object, name.c_str()), file, "replace " + what);
  }
  const Handle attr(
      check(H5Acreate2(object, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), file,
            "create " + what),
      H5Aclose);
  check(H5Awrite(attr.get(), mem_type, data), file, "write " + what);
}

Handle scalar_space(const std::string& file) {
  return Handle(check(H5Screate(H5S_SCALAR), file, "create scalar dataspace"), H5Sclose);
}

void set_string_attribute(hid_t object, const std::string& name, const std::string& value,
                          const std::string& file) {
  const Handle type = string_type(value.size(), file);
  write_attribute(object, name, type.get(), type.get(), scalar_space(file).get(), value.c_str(),
                  file);
}

void set_double_attribute(hid_t object, const std::string& name, double value,
                          const std::string& file) {
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalar_space(file).get(), &value,
                  file);
}

void set_int64_attribute(hid_t object, const std::string& name, std::int64_t value,
                         const std::string& file) {
  write_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, scalar_space(file).get(), &value,
                  file);
}

void set_int_array_attribute(hid_t object, const std::string& name, const std::vector<int>& values,
                             const std::string& file) {
  const hsize_t size = values.size();
  const Handle space(check(H5Screate_simple(1, &size, nullptr), file, "create dataspace"),
                     H5Sclose);
  write_attribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT, space.get(), values.data(), file);
}

Handle create_extendible(hid_t parent, const std::string& name, hid_t file_type,
                         const std::vector<hsize_t>& tail, hsize_t chunk_rows,
                         const std::string& file) {
  const int rank = static_cast<int>(tail.size() + 1);
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{chunk_rows};
  for (const hsize_t extent : tail) {
    dims.push_back(extent);
    // A zero extent cannot be chunked; make it unlimited instead (a scene without grains).
    max_dims.push_back(extent == 0 ? H5S_UNLIMITED : extent);
    chunk.push_back(std::max<hsize_t>(extent, 1));
  }
  const std::string what = "dataset " + name;
  const Handle space(check(H5Screate_simple(rank, dims.data(), max_dims.data()), file,
                           "create dataspace of " + what),
                     H5Sclose);
  const Handle dcpl = untimed_plist(H5P_DATASET_CREATE, file);
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), file, "chunk " + what);
  return Handle(check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                 dcpl.get(), H5P_DEFAULT),
                      file, "create " + what),
                H5Dclose);
}

void append_rows(const Handle& dataset, hsize_t rows, hid_t mem_type, const void* data,
                 const std::string& file, const std::string& what) {
  if (rows == 0) return;
  std::array<hsize_t, 3> dims{};
  int rank = 0;
  {
    const Handle space(check(H5Dget_space(dataset.get()), file, "get dataspace of " + what),
                       H5Sclose);
    rank = check(H5Sget_simple_extent_ndims(space.get()), file, "get rank of " + what);
    if (rank < 1 || rank > 3) throw RuntimeFailure("HDF5 file '" + file + "': bad rank " + what);
    check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), file,
          "get extent of " + what);
  }
  const std::array<hsize_t, 3> start{dims[0], 0, 0};
  std::array<hsize_t, 3> count = dims;
  count[0] = rows;
  dims[0] += rows;
  check(H5Dset_extent(dataset.get(), dims.data()), file, "extend " + what);
  hsize_t elements = 1;
  for (int d = 0; d < rank; ++d) elements *= count[static_cast<std::size_t>(d)];
  if (elements == 0) return;  // rows of zero particles: the new extent is all there is
  const Handle file_space(check(H5Dget_space(dataset.get()), file, "get dataspace of " + what),
                          H5Sclose);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr),
        file, "select rows of " + what);
  const Handle mem_space(check(H5Screate_simple(rank, count.data(), nullptr), file,
                               "create memory dataspace of " + what),
                         H5Sclose);
  check(H5Dwrite(dataset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
        file, "write " + what);
}

namespace {

// A time-independent 1-D dataset of `size` values stored as `file_type`, read from `data` as
// `mem_type`; returns the dataset (its attributes are the caller's).
Handle write_fixed_1d(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                      hsize_t size, const void* data, const std::string& file) {
  const std::string what = "dataset " + name;
  const Handle space(check(H5Screate_simple(1, &size, nullptr), file, "create dataspace"),
                     H5Sclose);
  const Handle dcpl = untimed_plist(H5P_DATASET_CREATE, file);
  Handle dataset(check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                  dcpl.get(), H5P_DEFAULT),
                       file, "create " + what),
                 H5Dclose);
  if (size > 0) {
    check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file,
          "write " + what);
  }
  return dataset;
}

}  // namespace

void write_fixed_doubles(hid_t parent, const std::string& name, const std::vector<double>& data,
                         const std::string& unit, const std::string& file) {
  const Handle dataset = write_fixed_1d(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                        data.size(), data.data(), file);
  set_string_attribute(dataset.get(), "unit", unit, file);
}

void write_fixed_int64s(hid_t parent, const std::string& name,
                        const std::vector<std::int64_t>& data, const std::string& file) {
  write_fixed_1d(parent, name, H5T_STD_I64LE, H5T_NATIVE_INT64, data.size(), data.data(), file);
}

}  // namespace vibro::io::h5
