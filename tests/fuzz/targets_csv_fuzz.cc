// libFuzzer target: the CSV table reader (targets and reference curves). Any input gives a table
// or an InputError; every other exception, a crash, a hang or a leak is a bug. A table read has
// a name per column and a value per row and column. A table is also read as an axle's sweep
// (`analyze --sweep FILE.csv`): a path or an InputError, and as an axle's measured curves
// (`identify AXLE --curves`): one target per curve column. The text is also read as an axle
// target (`--target SWEEP:COLUMN=AIM`): a target or an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/error.h"
#include "core/io/axle_sweep_table.h"
#include "core/io/csv_table.h"
#include "problems/axle_design_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const suspopt::AxleTarget target = suspopt::ParseAxleTarget(text);
    if (target.column.empty() || !std::isfinite(target.value) ||
        (target.kind == suspopt::AxleTargetKind::kProportional && target.of.empty()) ||
        (target.tolerance && !(*target.tolerance > 0.0))) {
      __builtin_trap();
    }
  } catch (const suspopt::InputError&) {
  }
  try {
    const suspopt::CsvTable table = suspopt::ParseCsvTable(text, "fuzz.csv");
    if (table.names.size() != table.columns.size() ||
        table.names.size() > suspopt::kMaxCsvColumns) {
      __builtin_trap();
    }
    for (const auto& column : table.columns) {
      if (column.size() != table.rows()) __builtin_trap();
    }
    const suspopt::AxlePath path = suspopt::AxleSweepOf(table, /*steers=*/true);
    if (path.size() != table.rows() || path.design_index >= path.size()) __builtin_trap();
    const suspopt::MeasuredAxleCurves curves = suspopt::MeasuredCurvesOf(table);
    for (const suspopt::AxleTarget& t : suspopt::MeasuredTargets(curves, 0)) {
      if (curves.table.Find(t.column) == nullptr || t.column == "travel_mm_left") __builtin_trap();
    }
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
