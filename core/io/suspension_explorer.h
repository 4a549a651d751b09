// Reading suspension-explorer's geometry and sweep files (docs/import.md): that tool's public YAML
// format (ISO 8855 axes, millimetres, hardpoints as {x, y, z}; double wishbone and MacPherson,
// corner and axle) as suspopt's mechanism description, for `suspopt import suspension-explorer`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt {

// What the file may leave out and suspopt's vehicle block needs (fractions in [0, 1]).
struct SuspensionExplorerOptions {
  std::optional<double> brake_front_fraction = std::nullopt;  // for a file without front_brake_bias
  std::optional<double> drive_front_fraction = std::nullopt;  // for a file without driven_axle
};

struct SuspensionExplorerImport {
  // A corner, or an axle's left corner with its `axle` block (right: mirror unless `right`).
  MechanismDescription corner;
  // An axle's explicit right corner (the file's hardpoints.right), to be written to its own file.
  std::optional<MechanismDescription> right = std::nullopt;
  // An axle's sweep from the sweep file, position by position (a design row among them); empty
  // without a sweep file. A corner's sweep becomes its `travel` or `steering.travel` instead.
  std::vector<AxleInput> axle_sweep = {};
  // One line each: what the files hold that suspopt leaves out, and why (never a geometry that
  // changes the kinematics: that is refused).
  std::vector<std::string> notes = {};

  bool is_axle() const { return corner.axle.has_value(); }
};

// Converts a geometry file's text (`source` names it in messages) and, when given, a sweep
// file's. The result is not validated as a mechanism yet (see ImportSuspensionExplorer in
// usecases/import_mechanism.h). Throws InputError, one line "SOURCE:LINE: KEY: what", for what
// the peer's own reader refuses (a YAML error, an unknown or missing key, a number that is not
// one) and for what suspopt does not model: a suspension type other than double_wishbone and
// macpherson, a camber shim set away from its design thickness, units other than
// millimetres, a sweep target other than the wheel centre's height and the rack, a corner sweep
// moving both at once or not an even range through the design, an axle sweep without a design
// position.
SuspensionExplorerImport ParseSuspensionExplorer(std::string_view geometry,
                                                 const std::string& geometry_source,
                                                 std::optional<std::string_view> sweep,
                                                 const std::string& sweep_source,
                                                 const SuspensionExplorerOptions& options);

// The same from files (read as ReadInputFile reads them: its errors too).
SuspensionExplorerImport LoadSuspensionExplorer(const std::string& geometry_path,
                                                const std::optional<std::string>& sweep_path,
                                                const SuspensionExplorerOptions& options);

}  // namespace suspopt
