// Bringing a car from another tool: its files converted to suspopt's (docs/import.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/suspension_explorer.h"

namespace suspopt {

struct ImportRequest {
  std::string geometry;                             // the peer's geometry file
  std::optional<std::string> sweep = std::nullopt;  // its sweep file
  std::string out;                                  // the mechanism file to write
  SuspensionExplorerOptions options = {};
};

// One file of a conversion: its path and its text.
struct ImportedFile {
  std::string path;
  std::string text;
};

// A conversion, ready to write: `mechanism` (the request's `out`: the corner, or the axle's
// file), an explicit right corner's file beside it, an axle sweep's table (its `sweep_positions`
// rows) beside it, SuspensionExplorerImport's notes, and every file's text in `files`.
struct ImportOutcome {
  std::string mechanism;
  std::optional<std::string> right_file = std::nullopt;
  std::optional<std::string> sweep_table = std::nullopt;
  std::size_t sweep_positions = 0;
  bool axle = false;
  std::vector<std::string> notes = {};
  std::vector<ImportedFile> files = {};

  // The paths of `files`: what WriteImport writes.
  std::vector<std::string> paths() const;
};

// Reads suspension-explorer's geometry (and sweep) files, converts them and checks that the
// result is a mechanism suspopt builds (Mechanism, or AxleMechanism for an axle); writes
// nothing. The files: `out`; for an axle with an explicit right corner, its file
// TaggedPath(out, "right") named in the axle block; for an axle sweep, its table (OUT without
// extension + ".sweep.csv") for `analyze OUT --sweep TABLE`. Throws InputError:
// LoadSuspensionExplorer's, and "GEOMETRY: as a suspopt mechanism: KEY: what" for a conversion
// suspopt cannot build (a degenerate axis, a rocker point on its axis, ...).
ImportOutcome ConvertSuspensionExplorer(const ImportRequest& request);

// Writes every file of `outcome` as one batch (core/io/output_file.h OutputBatch): all or, after
// an error or a signal, none. The caller checks the paths against the inputs first. Throws
// OutputError when a file cannot be written.
void WriteImport(const ImportOutcome& outcome);

}  // namespace suspopt
