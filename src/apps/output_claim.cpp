#include "apps/output_claim.hpp"

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "core/errors.hpp"

namespace vibro::apps {

std::vector<io::OutputLock> claim_outputs(std::vector<io::NamedFile> outputs,
                                          const std::vector<io::NamedFile>& inputs) {
  for (io::NamedFile& out : outputs) {
    if (out.path.empty()) continue;
    out.temporaries.push_back(io::partial_path_for(out.path));
    out.temporaries.push_back(io::lock_path_for(out.path));
  }
  for (const io::NamedFile& out : outputs) {
    if (out.path.empty()) continue;
    io::check_output_is_regular_file(out.path, out.what);
    io::check_output_path_writable(out.path);
  }
  io::check_names_apart(outputs, inputs);
  // A temporary name is unlinked and recreated when the writing starts; a directory there cannot
  // be (and is not ours to remove): refused now rather than after the work.
  for (const io::NamedFile& out : outputs) {
    for (const std::string& name : out.temporaries) {
      std::error_code ec;
      if (std::filesystem::is_directory(std::filesystem::symlink_status(name, ec))) {
        throw InputError(out.what + " '" + out.path + "': its temporary name '" + name +
                         "' is a directory, expected no file there (remove it; nothing was "
                         "written)");
      }
    }
  }
  std::vector<io::OutputLock> locks;
  for (const io::NamedFile& out : outputs) {
    if (!out.path.empty()) locks.emplace_back(out.path, out.what);
  }
  return locks;
}

}  // namespace vibro::apps
