// libFuzzer target: the mechanism file reader and the Mechanism's validation. Any input either
// gives a Mechanism or an InputError; every other exception, a crash, a hang or a leak is a bug.
// Also writes each accepted mechanism back and reads it again: the writer's quoting must hold
// for whatever the reader accepts.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "core/common/error.h"
#include "core/io/mechanism_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const suspopt::Mechanism mechanism = suspopt::ParseMechanism(text, "fuzz.yaml");
    std::ostringstream rewritten;
    suspopt::WriteMechanismFile(mechanism.description(), rewritten, mechanism.name());
    const suspopt::Mechanism again = suspopt::ParseMechanism(rewritten.str(), "rewritten.yaml");
    if (again.name() != mechanism.name() ||
        again.chassis_joints().size() != mechanism.chassis_joints().size()) {
      __builtin_trap();
    }
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
