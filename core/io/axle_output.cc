#include "core/io/axle_output.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "core/io/internal/csv.h"
#include "core/io/output_file.h"
#include "core/io/text_table.h"

namespace suspopt {
namespace {

std::string Number(double v, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

bool IsCount(const AxleColumn& c) { return c.name.starts_with("iterations"); }

}  // namespace

void WriteAxleCsv(const AxleTable& table, std::ostream& out) {
  for (std::size_t k = 0; k < table.columns.size(); ++k) {
    out << (k ? "," : "") << CsvField(table.columns[k].name);
  }
  out << "\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
      const AxleColumn& c = table.columns[k];
      out << (k ? "," : "") << Number(c.values[i], IsCount(c) ? "%.0f" : "%.12g");
    }
    out << "\n";
  }
}

void WriteAxleFile(const std::string& path, const AxleMechanism& axle, const AxleSweepData& sweep,
                   const AxleTable& table) {
  std::ostringstream out;
  if (path.ends_with(".json")) {
    nlohmann::json columns = nlohmann::json::object();
    nlohmann::json units = nlohmann::json::object();
    nlohmann::json definitions = nlohmann::json::object();
    for (const AxleColumn& c : table.columns) {
      nlohmann::json values = nlohmann::json::array();
      for (double v : c.values) {
        if (IsCount(c)) {
          values.push_back(static_cast<int>(v));
        } else if (std::isfinite(v)) {
          values.push_back(v);
        } else {
          values.push_back(nullptr);
        }
      }
      columns[c.name] = std::move(values);
      units[c.name] = c.unit;
      definitions[c.name] = c.definition;
    }
    const nlohmann::json json{
        {"command", "analyze"},           {"axle", axle.name()},
        {"sweep", sweep.path.kind},       {"positions", sweep.path.size()},
        {"solved", sweep.solved_count()}, {"complete", sweep.complete()},
        {"status", sweep.Describe()},     {"columns", std::move(columns)},
        {"units", std::move(units)},      {"definitions", std::move(definitions)}};
    out << json.dump(1) << "\n";
  } else {
    WriteAxleCsv(table, out);
  }
  WriteOutputFile(path, out.str());
}

void WriteAxleSummary(const AxleTable& table, std::size_t every, std::ostream& out) {
  std::vector<const AxleColumn*> shown;
  std::vector<std::string> header;
  for (const AxleColumn& c : table.columns) {
    const std::string& n = c.name;
    const bool wanted = n == "travel_mm_left" || n == "travel_mm_right" || n == "rack_mm" ||
                        n == "roll_deg" || n == "heave_mm" || n == "track_mm" ||
                        n == "roll_centre_height_mm" || n == "roll_centre_lateral_mm" ||
                        n.starts_with("camber_deg_") || n.starts_with("toe_deg_") ||
                        n.ends_with("_twist_deg") || n.ends_with("_heave_angle_deg") ||
                        n.ends_with("_length_mm") || n == "roll_stiffness_nm_per_deg";
    // The corners' columns end in their side's suffix: "_length_mm" is the heave link's alone.
    if (!wanted) continue;
    shown.push_back(&c);
    header.push_back(n);
  }
  TextTable text(header);
  const std::size_t step = every == 0 ? 1 : every;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i % step != 0 && i + 1 != table.size()) continue;
    std::vector<std::string> row;
    for (const AxleColumn* c : shown) {
      // No "-0.000": a value that rounds to zero prints as zero.
      const double v = c->values[i];
      row.push_back(Number(std::abs(v) < 5e-4 ? 0.0 : v, "%.3f"));
    }
    text.AddRow(std::move(row));
  }
  out << text.Aligned();
}

}  // namespace suspopt
