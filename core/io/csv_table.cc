#include "core/io/csv_table.h"

#include <csv.h>

#include <charconv>
#include <memory>
#include <new>
#include <set>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/input_file.h"

namespace suspopt {
namespace {

// What libcsv's callbacks fill: the fields of the record being read, then the table.
struct CsvRecordReader {
  CsvTable* table = nullptr;
  int line = 0;  // the physical line being fed
  std::vector<std::string> fields;
  std::string error;  // the first error: nothing after it is kept, and the parse stops

  std::string Where(int field) const {
    std::string where = table->path + ":" + std::to_string(line) + ": ";
    if (field >= 0 && static_cast<std::size_t>(field) < table->names.size()) {
      where += Printable(table->names[static_cast<std::size_t>(field)], 60) + ": ";
    }
    return where;
  }

  void AddField(std::string_view text) {
    if (!error.empty()) return;
    if (fields.size() == kMaxCsvColumns) {
      error = Where(-1) + "more than " + std::to_string(kMaxCsvColumns) +
              " fields in a record, the limit of a table";
      return;
    }
    fields.emplace_back(text);
  }

  void EndRecord() {
    if (!error.empty()) return;
    if (table->names.empty()) {
      std::set<std::string> seen;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        if (fields[f].empty()) {
          error = Where(-1) + "column " + std::to_string(f + 1) + " of the header has no name";
          return;
        }
        if (!seen.insert(fields[f]).second) {
          error = Where(-1) + "column " + Quoted(fields[f]) + " appears twice in the header";
          return;
        }
      }
      table->names = fields;
      table->columns.assign(fields.size(), {});
    } else if (fields.size() != table->names.size()) {
      error = Where(-1) + std::to_string(fields.size()) + " fields where the header has " +
              std::to_string(table->names.size());
      return;
    } else {
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::string& text = fields[f];
        double value = 0.0;
        const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || status != std::errc() || end != text.data() + text.size()) {
          error = Where(static_cast<int>(f)) + Quoted(text) + " is not a number";
          return;
        }
        table->columns[f].push_back(value);
      }
      table->lines.push_back(line);
    }
    fields.clear();
  }
};

void OnField(void* text, std::size_t size, void* data) {
  static_cast<CsvRecordReader*>(data)->AddField({static_cast<const char*>(text), size});
}
void OnRecord(int, void* data) { static_cast<CsvRecordReader*>(data)->EndRecord(); }

}  // namespace

const std::vector<double>* CsvTable::Find(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) return &columns[c];
  }
  return nullptr;
}

CsvTable ParseCsvTable(std::string_view text, const std::string& path) {
  CsvTable table;
  table.path = path;
  CsvRecordReader reader;
  reader.table = &table;
  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI) != 0) throw std::bad_alloc();
  const std::unique_ptr<csv_parser, void (*)(csv_parser*)> owner(&parser, csv_free);
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) text.remove_prefix(3);
  // Fed one physical line at a time, so that a record ends on the line being fed.
  while (!text.empty() && reader.error.empty()) {
    ++reader.line;
    const std::size_t end = text.find('\n');
    std::string line(text.substr(0, end));
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    line += '\n';
    if (csv_parse(&parser, line.data(), line.size(), OnField, OnRecord, &reader) != line.size()) {
      throw InputError(reader.Where(-1) + "malformed CSV: " + csv_strerror(csv_error(&parser)));
    }
  }
  if (!reader.error.empty()) throw InputError(reader.error);
  if (csv_fini(&parser, OnField, OnRecord, &reader) != 0) {
    throw InputError(reader.Where(-1) + "malformed CSV: " + csv_strerror(csv_error(&parser)));
  }
  if (!reader.error.empty()) throw InputError(reader.error);
  if (table.names.empty()) throw InputError(path + ": empty file: no header row");
  if (table.rows() == 0) throw InputError(path + ": no data rows after the header");
  return table;
}

CsvTable ReadCsvTable(const std::string& path) {
  return ParseCsvTable(ReadInputFile(path, "CSV file"), path);
}

}  // namespace suspopt
