#pragma once
// Ownership of HDF5 identifiers, and HDF5 failures turned into vibro exceptions that name the
// file and the operation (HDF5's own error stack printing is switched off).
#include <hdf5.h>

#include <string>
#include <string_view>
#include <utility>

#include "core/errors.hpp"

namespace vibro::io::h5 {

// Closes its identifier with the matching H5?close function when destroyed, so that an exception
// thrown half-way through building a file leaks nothing that would keep the file open.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now. Returns false if HDF5 reported a failure: closing a file flushes it, so the
  // writer must see that failure rather than lose it in a destructor.
  bool close() noexcept {
    if (id_ < 0) return true;
    const herr_t status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status >= 0;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Stops HDF5 from printing its error stack to stderr; vibro reports errors through exceptions.
void silence_error_printing();

// "HDF5 file '<file>': <operation> failed (<innermost HDF5 message>)"; clears the error stack.
std::string failure_message(const std::string& file, std::string_view operation);

// Returns `result` unless it is negative (HDF5's failure convention), in which case throws Error.
template <class Error = RuntimeFailure, class T>
T check(T result, const std::string& file, std::string_view operation) {
  if (result < 0) throw Error(failure_message(file, operation));
  return result;
}

}  // namespace vibro::io::h5
