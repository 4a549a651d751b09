// A CSV file of numbers with a header row (RFC 4180, through libcsv): the format `analyze --out`
// writes, read back for targets and comparisons.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace suspopt {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;            // the header, in file order
  std::vector<std::vector<double>> columns;  // columns[c][row]; may hold ±inf and NaN as written
  std::vector<int> lines;                    // the file line of each row

  std::size_t rows() const { return lines.size(); }
  // The column named `name`, or nullptr.
  const std::vector<double>* Find(std::string_view name) const;
};

// Reads `path`: the first record names the columns (unique, not empty), every further record
// holds one number per column (std::from_chars; "inf", "-inf" and "nan" included). Throws
// InputError as `FILE:LINE: COLUMN: what` for a field that is not a number, a record with the
// wrong field count, a duplicate or empty column name, malformed quoting, an unreadable or empty
// file, or a file without data rows.
CsvTable ReadCsvTable(const std::string& path);

}  // namespace suspopt
