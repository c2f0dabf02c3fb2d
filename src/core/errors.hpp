#pragma once
// Error kinds that map onto the CLI's exit codes: bad input -> 2, runtime failure -> 1.
#include <stdexcept>
#include <string>

namespace vibro::inline core {

// Bad user input (config, packing file, CLI value). The message names the key, the value and
// what was expected; the CLI exits with code 2 and writes nothing.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure while running (instability, I/O). The CLI exits with code 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vibro::core
