// An axle sweep given as a table (`analyze --sweep FILE.csv`, docs/axles.md "Sweeps").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "core/kinematics/axle_sweep.h"

namespace suspopt {

// The rows of the CSV file at `path`, in order, as an axle path of kind "table": the columns
// travel_mm_left, travel_mm_right and rack_mm (mm; a missing one at 0, other columns ignored:
// an axle's own --out table reads back). `steers`: whether the axle has a rack. Throws
// InputError as "FILE:LINE: COLUMN: what" for a value that is not finite or beyond
// limits::kMaxCoordinateMm and for a rack_mm other than 0 when the axle has no rack ("FILE:LINE:
// rack_mm: the axle has no rack"), "FILE: sweep: ..." for a table with none of the three
// columns, more rows than limits::kMaxSweepPositions or no design row (all three 0), and
// ReadCsvTable's errors.
AxlePath ReadAxleSweepTable(const std::string& path, bool steers);
// The same from a table already read (its path names it in messages).
AxlePath AxleSweepOf(const CsvTable& table, bool steers);

// The first row of `table` whose rack_mm is not 0, for an axle without a rack to refuse; nullopt
// when there is none (or no rack_mm column).
std::optional<std::size_t> FirstRackRow(const CsvTable& table);

// "FILE:LINE: rack_mm: the axle has no rack" of `table`'s `row`.
std::string NoRackMessage(const CsvTable& table, std::size_t row);

// `positions` as the CSV table ReadAxleSweepTable reads back to the same values (a header row,
// then one row per position, 17 significant digits).
std::string AxleSweepTableText(const std::vector<AxleInput>& positions);

}  // namespace suspopt
