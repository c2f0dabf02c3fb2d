#include "io/h5_handle.hpp"

namespace vibro::io::h5 {

void silence_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {
// H5E_WALK_UPWARD visits the most specific entry first; keep only that one.
herr_t keep_innermost(unsigned n, const H5E_error2_t* entry, void* out) {
  if (n == 0 && entry != nullptr) {
    auto& text = *static_cast<std::string*>(out);
    if (entry->func_name != nullptr) text = entry->func_name;
    if (entry->desc != nullptr && entry->desc[0] != '\0') {
      text += text.empty() ? "" : ": ";
      text += entry->desc;
    }
  }
  return 0;
}
}  // namespace

std::string failure_message(const std::string& file, std::string_view operation) {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &detail);
  H5Eclear2(H5E_DEFAULT);
  std::string message = "HDF5 file '" + file + "': " + std::string(operation) + " failed";
  if (!detail.empty()) message += " (" + detail + ")";
  return message;
}

}  // namespace vibro::io::h5
