// Errors raised by suspopt. Each carries one line a user can act on, and every one derives from
// suspopt::Error, so that a program catches them all with one handler; the kind says what was
// wrong. The library throws InputError, SpecError and OutputError (and std::invalid_argument or
// std::logic_error for a broken contract of the program itself: a size that does not match);
// UsageError is the command line's own.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace suspopt {

// The base of every suspopt error.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: a file that is malformed, a mechanism that is inconsistent or degenerate, a value a
// reader or a model refuses. `key()` names the offending entry with its dotted path in the
// mechanism file (`links.lower_arm.chassis`), empty when unknown; the file reader uses it to add
// the file name and line to the message.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message, std::string key = {})
      : Error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// A use case's spec holds a value it refuses: `spec()` names the spec type (ParetoStudySpec),
// `field()` the member as the spec spells it ("objectives", "design.targets"), `reason()` what is
// wrong; what() is "SPEC::FIELD: reason". The command line says it with the option the user
// typed (`--objectives: reason`, exit 2), the Python module with the keyword (`objectives: ...`).
class SpecError : public Error {
 public:
  SpecError(std::string spec, std::string field, std::string reason)
      : Error(spec + "::" + field + ": " + reason),
        spec_(std::move(spec)),
        field_(std::move(field)),
        reason_(std::move(reason)) {}
  const std::string& spec() const { return spec_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string spec_;
  std::string field_;
  std::string reason_;
};

// An output that could not be written: the message names the path and the system's error
// ("out/report.json: cannot write: No space left on device"). The command exits 1.
class OutputError : public Error {
 public:
  using Error::Error;
};

// A request that cannot run as given: an option value out of range, not finite or malformed,
// outputs that collide with an input or with each other, two studies that cannot be compared.
// The command exits 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace suspopt
