#pragma once
// What every command does with its outputs before any work (issue 24, item 2): each output path
// must be writable and a regular file or a new name (not /dev/null, a FIFO, a directory), no
// output name or temporary name may be an input or another output's name, and each output is
// locked for this process (io/output_lock.hpp: a second vibro writing it is refused at once).
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/output_lock.hpp"

namespace vibro::apps {

// Checks (regular file or new name, writable directory, names apart) and locks `outputs`
// (NAME.partial and NAME.lock are added to each one's temporaries);
// InputError naming the option (`what`) and the path on the first problem. The returned locks
// must live until the outputs are written.
std::vector<io::OutputLock> claim_outputs(std::vector<io::NamedFile> outputs,
                                          const std::vector<io::NamedFile>& inputs);

}  // namespace vibro::apps
