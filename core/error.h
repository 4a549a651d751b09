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

}  // namespace suspopt
