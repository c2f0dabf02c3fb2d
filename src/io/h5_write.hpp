#pragma once
// Building blocks for HDF5 files that can be checked byte for byte: every group and dataset is
// created without object timestamps (H5MD recommends them, but two identical runs would then
// differ; docs/architecture.md, "Outputs that can be checked byte for byte"). Strings are
// fixed-length, null-terminated UTF-8, as H5MD asks. Failures throw RuntimeFailure naming `file`.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/h5_handle.hpp"

namespace vibro::io::h5 {

// A creation property list (group, dataset or file class) with object time tracking off.
Handle untimed_plist(hid_t plist_class, const std::string& file);

Handle open_or_create_group(hid_t parent, const std::string& name, const std::string& file);

// The fixed-length string type that holds `length` bytes plus the terminator.
Handle string_type(std::size_t length, const std::string& file);
Handle scalar_space(const std::string& file);

// Creates (replacing an existing one of that name) and writes an attribute.
void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t mem_type,
                     hid_t space, const void* data, const std::string& file);
void set_string_attribute(hid_t object, const std::string& name, const std::string& value,
                          const std::string& file);
void set_double_attribute(hid_t object, const std::string& name, double value,
                          const std::string& file);
void set_int64_attribute(hid_t object, const std::string& name, std::int64_t value,
                         const std::string& file);
void set_int_array_attribute(hid_t object, const std::string& name, const std::vector<int>& values,
                             const std::string& file);

// A dataset of shape [0][tail...] that grows along its first dimension, chunked by `chunk_rows`.
Handle create_extendible(hid_t parent, const std::string& name, hid_t file_type,
                         const std::vector<hsize_t>& tail, hsize_t chunk_rows,
                         const std::string& file);

// Grows `dataset` (rank 1 to 3) by `rows` along its first dimension and writes them from `data`,
// laid out in C order. `what` names the dataset in error messages.
void append_rows(const Handle& dataset, hsize_t rows, hid_t mem_type, const void* data,
                 const std::string& file, const std::string& what);

// A time-independent float64 dataset [n] with a `unit` attribute.
void write_fixed_doubles(hid_t parent, const std::string& name, const std::vector<double>& data,
                         const std::string& unit, const std::string& file);

// A time-independent int64 dataset [n] (ids, species).
void write_fixed_int64s(hid_t parent, const std::string& name,
                        const std::vector<std::int64_t>& data, const std::string& file);

}  // namespace vibro::io::h5
