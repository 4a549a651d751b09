// Errors raised by suspopt: each carries a message a user can act on.
#pragma once

#include <stdexcept>
#include <string>

namespace suspopt {

// Bad input: a mechanism that is malformed, inconsistent or degenerate. `key()` names the offending
// entry with its dotted path in the mechanism file (`links.lower_arm.chassis`), empty when unknown;
// the file reader uses it to add the file name and line to the message.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message, std::string key = {})
      : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// An output that could not be written: the message names the path and the system's error
// ("out/report.json: cannot write: No space left on device"). The command exits 1.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bad command line: an option value out of range, not finite or malformed, or outputs that
// collide with an input or with each other. The command exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace suspopt
