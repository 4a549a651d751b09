// libFuzzer target: the mechanism file reader and the Mechanism's validation. Any input either
// gives a Mechanism or an InputError; every other exception, a crash, a hang or a leak is a bug.
// Also writes each accepted mechanism back and reads it again: the writer's quoting must hold
// for whatever the reader accepts. A mirrored axle (an axle block with `right: mirror`) is built
// and swept too: the axle's validation, its bump and roll paths and its table (a right corner's
// file is not read: the fuzzer's text would name files on the machine). The same text goes
// through the suspension-explorer importer, and whatever it converts is built (an explicit right
// corner as its own Mechanism) and read back from the file it writes.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>
#include <utility>

#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "core/io/suspension_explorer.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"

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
    if (mechanism.description().axle && !mechanism.description().axle->right_file) {
      const suspopt::AxleMechanism axle = suspopt::ParseAxle(text, "fuzz.yaml");
      for (const suspopt::TravelRange range : {suspopt::TravelRange{-5.0, 5.0, 5.0}}) {
        for (suspopt::AxlePath path :
             {suspopt::AxlePath::Bump(range), suspopt::AxlePath::Roll(range)}) {
          suspopt::AxleSweepData data(std::move(path), /*with_velocities=*/true);
          suspopt::RunAxleSweep(axle, {}, data);
          if (data.design_solved()) suspopt::ComputeAxleTable(axle, data);
        }
      }
    }
  } catch (const suspopt::InputError&) {
  }
  try {
    suspopt::SuspensionExplorerImport imported =
        suspopt::ParseSuspensionExplorer(text, "fuzz.yaml", std::nullopt, "", {});
    if (imported.right) {
      imported.corner.axle->right_file = "right.yaml";  // as ImportSuspensionExplorer names it
      suspopt::AxleMechanism{imported.corner, imported.right};
    } else if (imported.is_axle()) {
      suspopt::AxleMechanism{imported.corner};
    } else {
      suspopt::Mechanism{imported.corner};
    }
    const suspopt::Mechanism back =
        suspopt::ParseMechanism(suspopt::MechanismFileText(imported.corner), "imported.yaml");
    if (back.name() != imported.corner.name) __builtin_trap();
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
