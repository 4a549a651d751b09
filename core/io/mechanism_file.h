// The mechanism file (YAML; docs/mechanism-file.md).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_design.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt {

// Parses mechanism YAML text. `source` names it in messages (a file path). Throws InputError whose
// message reads "SOURCE:LINE: KEY: what was expected" for an empty or binary text, a YAML syntax
// error, a second YAML document, a missing or unknown key, a value of the wrong type (a quoted
// "260" is a string), a NaN or infinite number, a value beyond the plausibility limits
// (core/common/input_limits.h), a name that breaks the rules of core/common/names.h, or an unknown
// link type. Does not check the mechanism's consistency: see LoadMechanism.
MechanismDescription ParseMechanismDescription(std::string_view text, const std::string& source);

// Reads, parses and validates a mechanism file into a Mechanism. Errors found by the validation
// (Mechanism's constructor) get the file and line of the offending key as well. Throws InputError,
// also when the file cannot be read, is a directory or is larger than limits::kMaxInputFileBytes.
Mechanism LoadMechanism(const std::string& path);

// The same from text (for tests and programs that build files in memory).
Mechanism ParseMechanism(std::string_view text, const std::string& source);

// Reads an axle (docs/axles.md): the file's corner, which is the left one, with its `axle` block,
// and the right corner's file when the block names one (a path relative to the file's directory,
// read as LoadMechanism reads it). Throws InputError: the file's own errors as LoadMechanism's,
// the right file's with its own path and line, "FILE:LINE: axle...: what" for the axle's (see
// AxleMechanism), and for a file without an axle block or a right file with one.
AxleMechanism LoadAxle(const std::string& path);
// The same from text; `source` is its path (a right file is found beside it).
AxleMechanism ParseAxle(std::string_view text, const std::string& source);
// The descriptions LoadAxle builds its AxleMechanism from (checked as it checks them): what an
// axle's optimisation moves and writes.
AxleDesign LoadAxleDesign(const std::string& path);
AxleDesign ParseAxleDesign(std::string_view text, const std::string& source);

// The file an axle file at `axle_path` reads its right corner from (its `axle.right`, relative to
// its directory; docs/axles.md), for the commands' check that no output overwrites an input;
// nullopt for a mirrored axle or a corner.
std::optional<std::string> RightCornerPath(const std::string& axle_path,
                                           const MechanismDescription& left);
// The files an axle is read from: `axle_path` and, when it names one, its right corner's.
std::vector<std::string> AxleFiles(const std::string& axle_path, const AxleDesign& design);

// Writes `description` as a mechanism file that ParseMechanismDescription reads back to the same
// values (coordinates with 12 significant digits, ample for 1e-6 mm), every string through
// yaml-cpp's emitter (quoted where YAML needs it). `comment`, when not empty, heads the file as a
// YAML comment; control characters in it become '?', so it stays one comment line.
void WriteMechanismFile(const MechanismDescription& description, std::ostream& out,
                        std::string_view comment = {});

// The same file as text: what a result's JSON holds under "mechanism_file" (docs/report.md), so
// that `suspopt report` and programs can rebuild the mechanism a result came from.
// `comment` as WriteMechanismFile's.
std::string MechanismFileText(const MechanismDescription& description,
                              std::string_view comment = {});

}  // namespace suspopt
