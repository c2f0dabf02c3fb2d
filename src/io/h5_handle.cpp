#include "io/h5_handle.hpp"

namespace vibro::io::h5 {

namespace {
// HDF5 1.10 (Debian 12 ships 1.10.8) frees a file's structure when H5Fclose fails half-way (a
// write error: disk full, file-size limit) but leaves its identifier registered; the library's
// own atexit handler then closes it again and segfaults (HDFFV-11052, fixed in 1.14). vibro
// closes every file itself and reports failures, so that handler has nothing left to do:
// switch it off before the library initialises (this runs before main()).
const bool kNoAtexitClose = [] {
  H5dont_atexit();
  return true;
}();
}  // namespace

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
