// A CSV file of numbers with a header row (RFC 4180, through libcsv): the format `analyze --out`
// writes, read back for targets and comparisons.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"

namespace suspopt {

struct CsvTable {
  std::string path;
  std::vector<std::string> names = {};            // the header, in file order
  std::vector<std::vector<double>> columns = {};  // columns[c][row]; may hold ±inf and NaN
  std::vector<int> lines = {};                    // the file line of each row

  std::size_t rows() const { return lines.size(); }
  // The column named `name`, or nullptr.
  const std::vector<double>* Find(std::string_view name) const;
};

// The most columns a table may have: `analyze --out` writes about 50.
inline constexpr std::size_t kMaxCsvColumns = 1000;

// The table in `text`, read from `path` (for messages): an optional UTF-8 byte-order mark (as
// spreadsheets write it), then a first record that names the columns (unique, not empty, at most
// kMaxCsvColumns), then records of one number per column (std::from_chars; "inf", "-inf" and
// "nan" included). Throws InputError as `FILE:LINE: COLUMN: what` for a field that is not a
// number, a record with the wrong field count, too many columns, a duplicate or empty column
// name, malformed quoting, an empty text, or one without data rows. Untrusted text in messages is
// quoted (core/common/names.h).
CsvTable ParseCsvTable(std::string_view text, const std::string& path);

// ParseCsvTable of the regular file at `path`, read with ReadInputFile (at most 16 MiB, checked
// while reading; "is a directory", read errors and a missing file are InputErrors of their own).
CsvTable ReadCsvTable(const std::string& path);

}  // namespace suspopt
