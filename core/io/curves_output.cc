#include "core/io/curves_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"

namespace suspopt {
namespace {

// The output columns in order: travel, value channels, the solver's two, rate channels.
struct Column {
  std::string_view name;
  const Channel* channel;  // nullptr for travel_mm, rack_mm, max_residual_mm, iterations
  int table_index;
};

// The first columns (docs/cli.md "analyze --out"): travel, the conventional functions, the wheel
// centre and contact point, the solver's two; then the rest of the table's channels in registry
// order: values (the paper's own first), first-order, then rates.
std::vector<Column> ColumnsOf(const ChannelTable& table) {
  std::vector<Column> columns = {{"travel_mm", nullptr, -1}};
  if (!table.rack.empty()) columns.push_back({"rack_mm", nullptr, -1});
  std::vector<Column> extended;
  bool solver_columns = false;
  for (const Channel::Kind kind :
       {Channel::Kind::kValue, Channel::Kind::kFirstOrder, Channel::Kind::kRate}) {
    for (std::size_t c = 0; c < table.channels.size(); ++c) {
      const Channel& channel = table.channels[c];
      if (channel.kind != kind) continue;
      (solver_columns ? extended : columns)
          .push_back({channel.name, &channel, static_cast<int>(c)});
      if (channel.name == "contact_z_mm") {
        columns.push_back({"max_residual_mm", nullptr, -1});
        columns.push_back({"iterations", nullptr, -1});
        solver_columns = true;
      }
    }
  }
  if (!solver_columns) {
    columns.push_back({"max_residual_mm", nullptr, -1});
    columns.push_back({"iterations", nullptr, -1});
  }
  columns.insert(columns.end(), extended.begin(), extended.end());
  return columns;
}

double ValueAt(const Column& column, const ChannelTable& table, std::size_t i) {
  if (column.channel != nullptr) {
    return table.columns[static_cast<std::size_t>(column.table_index)][i];
  }
  if (column.name == "travel_mm") return table.travel[i];
  if (column.name == "rack_mm") return table.rack[i];
  if (column.name == "max_residual_mm") return table.max_residual_mm[i];
  return table.iterations[i];
}

// Rounds what would print as −0 to 0 at `decimals` decimals.
double Printable(double v, int decimals) {
  return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
}

}  // namespace

std::vector<CurvesColumn> CurvesColumns(const ChannelTable& table) {
  std::vector<CurvesColumn> out;
  for (const Column& column : ColumnsOf(table)) {
    CurvesColumn c{.name = std::string(column.name),
                   .unit = column.channel != nullptr     ? std::string(column.channel->unit)
                           : column.name == "iterations" ? ""
                                                         : "mm",
                   .values = {}};
    c.values.reserve(table.size());
    for (std::size_t i = 0; i < table.size(); ++i) c.values.push_back(ValueAt(column, table, i));
    out.push_back(std::move(c));
  }
  return out;
}

void WriteCurvesCsv(const ChannelTable& table, std::ostream& out) {
  const std::vector<Column> columns = ColumnsOf(table);
  for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << columns[k].name;
  out << "\n";
  char buffer[32];
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const double v = ValueAt(columns[k], table, i);
      if (columns[k].name == "iterations") {
        std::snprintf(buffer, sizeof buffer, "%d", static_cast<int>(v));
      } else {
        std::snprintf(buffer, sizeof buffer, "%.12g", v);
      }
      out << (k ? "," : "") << buffer;
    }
    out << "\n";
  }
}

nlohmann::json CurvesToJson(const Mechanism& mechanism, const ChannelTable& table) {
  nlohmann::json columns = nlohmann::json::object();
  nlohmann::json units = nlohmann::json::object();
  for (const Column& column : ColumnsOf(table)) {
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double v = ValueAt(column, table, i);
      if (column.name == "iterations") {
        values.push_back(static_cast<int>(v));
      } else {
        values.push_back(v);
      }
    }
    const std::string name(column.name);
    columns[name] = std::move(values);
    if (column.channel != nullptr) {
      units[name] = {{"unit", column.channel->unit}, {"definition", column.channel->definition}};
    }
  }
  return {{"mechanism", mechanism.name()},
          {"positions", table.size()},
          {"channels", std::move(units)},
          {"columns", std::move(columns)}};
}

nlohmann::json CurvesToJson(const Mechanism& mechanism, const SweepData& sweep,
                            const ChannelTable& table) {
  nlohmann::json json = CurvesToJson(mechanism, table);
  json["command"] = "analyze";
  json["mechanism_file"] = MechanismFileText(mechanism.description());
  json["complete"] = sweep.complete();
  json["reached_mm"] = {sweep.grid.travel[sweep.first_solved],
                        sweep.grid.travel[sweep.last_solved]};
  json["requested_mm"] = {sweep.grid.travel.front(), sweep.grid.travel.back()};
  json["status"] = sweep.complete() ? std::string("complete") : sweep.Describe();
  return json;
}

void WriteCurvesTable(const Mechanism& mechanism, const KinematicCurves& curves, double every_mm,
                      std::ostream& out) {
  char line[256];
  out << mechanism.name() << ": kinematic functions over the wheel travel\n";
  std::snprintf(line, sizeof line, "%9s %10s %10s %10s %10s %9s %11s %11s %9s\n", "travel", "toe",
                "camber", "d_toe", "d_camber", "d_track", "d_wheelbase", "max_resid", "newton");
  out << line;
  std::snprintf(line, sizeof line, "%9s %10s %10s %10s %10s %9s %11s %11s %9s\n", "mm", "deg",
                "deg", "deg", "deg", "mm", "mm", "mm", "iter");
  out << line;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const double t = curves.travel[i];
    const double phase = std::remainder(t, every_mm);
    if (i != 0 && i + 1 != curves.size() && std::abs(phase) > 1e-9) continue;
    const WheelKinematics& w = curves.wheel[i];
    std::snprintf(line, sizeof line, "%9.2f %10.4f %10.4f %10.4f %10.4f %9.3f %11.3f %11.2e %9d\n",
                  t, Printable(w.toe_in * kDegPerRad, 4), Printable(w.camber * kDegPerRad, 4),
                  Printable(curves.d_toe[i] * kDegPerRad, 4),
                  Printable(curves.d_camber[i] * kDegPerRad, 4), Printable(curves.d_track[i], 3),
                  Printable(curves.d_wheelbase[i], 3), curves.max_residual_mm[i],
                  curves.iterations[i]);
    out << line;
  }
  std::snprintf(
      line, sizeof line,
      "max |variation|: toe %.4f deg, camber %.4f deg, track %.3f mm, wheelbase %.3f mm\n",
      MaxAbsVariation(curves.d_toe) * kDegPerRad, MaxAbsVariation(curves.d_camber) * kDegPerRad,
      MaxAbsVariation(curves.d_track), MaxAbsVariation(curves.d_wheelbase));
  out << line;
}

void WriteCurvesFile(const std::string& path, const Mechanism& mechanism, const SweepData* sweep,
                     const ChannelTable& table) {
  std::ostringstream out;
  if (path.ends_with(".json")) {
    const nlohmann::json json =
        sweep != nullptr ? CurvesToJson(mechanism, *sweep, table) : CurvesToJson(mechanism, table);
    out << json.dump(1) << "\n";
  } else {
    WriteCurvesCsv(table, out);
  }
  WriteOutputFile(path, out.str());
}

}  // namespace suspopt
