// An axle sweep given as a table (`analyze --sweep FILE.csv`, docs/axles.md "Sweeps").
#pragma once

#include <string>
#include <vector>

#include "core/io/csv_table.h"
#include "core/kinematics/axle_sweep.h"

namespace suspopt {

// The rows of the CSV file at `path`, in order, as an axle path of kind "table": the columns
// travel_mm_left, travel_mm_right and rack_mm (mm; a missing one at 0, other columns ignored:
// an axle's own --out table reads back). Throws InputError as "FILE:LINE: COLUMN: what" for a
// value that is not finite or beyond limits::kMaxCoordinateMm, "FILE: ..." for a table with none
// of the three columns or without a design row (all three 0), and ReadCsvTable's errors.
AxlePath ReadAxleSweepTable(const std::string& path);
// The same from a table already read (its path names it in messages).
AxlePath AxleSweepOf(const CsvTable& table);

// `positions` as the CSV table ReadAxleSweepTable reads back to the same values (a header row,
// then one row per position, 17 significant digits).
std::string AxleSweepTableText(const std::vector<AxleInput>& positions);

}  // namespace suspopt
