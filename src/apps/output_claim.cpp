#include "apps/output_claim.hpp"

#include <utility>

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
  std::vector<io::OutputLock> locks;
  for (const io::NamedFile& out : outputs) {
    if (!out.path.empty()) locks.emplace_back(out.path, out.what);
  }
  return locks;
}

}  // namespace vibro::apps
