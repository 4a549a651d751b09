#include "usecases/html_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "core/io/input_file.h"
#include "core/io/output_file.h"
#include "core/kinematics/travel_grid.h"
#include "usecases/analyze.h"
#include "usecases/mechanism_scene.h"

namespace suspopt {
namespace {

using nlohmann::json;

// The paper's criteria first: the curves the page opens with.
constexpr std::array<std::string_view, 4> kCriteriaColumns{"d_track_mm", "d_wheelbase_mm",
                                                           "d_toe_deg", "d_camber_deg"};

// `value` to 1/scale (scale 1e3: 0.001 mm), so the page carries no more digits than it shows.
double Rounded(double value, double scale) {
  return std::isfinite(value) ? std::round(value * scale) / scale : value;
}
json Numbers(const std::vector<double>& values, double scale) {
  json out = json::array();
  for (const double v : values) {
    if (std::isfinite(v)) {
      out.push_back(Rounded(v, scale));
    } else {
      out.push_back(nullptr);
    }
  }
  return out;
}
json PointJson(const Vec3& p) {
  return {Rounded(p.x(), 1e3), Rounded(p.y(), 1e3), Rounded(p.z(), 1e3)};
}

// The scene's topology: the same for every design of the record (only the joints move).
json TopologyJson(const MechanismScene& scene) {
  json points = json::array();
  for (const ScenePoint& p : scene.points) points.push_back({{"name", p.name}, {"fixed", p.fixed}});
  json parts = json::array();
  for (const ScenePart& part : scene.parts) {
    json segments = json::array();
    for (const auto& [a, b] : part.segments) segments.push_back({a, b});
    json triangles = json::array();
    for (const auto& t : part.triangles) triangles.push_back({t[0], t[1], t[2]});
    parts.push_back({{"kind", std::string(ToString(part.kind))},
                     {"name", part.name},
                     {"segments", std::move(segments)},
                     {"triangles", std::move(triangles)}});
  }
  json envelopes = json::array();
  for (const auto& [point, box] : scene.envelopes) {
    envelopes.push_back(
        {{"point", point}, {"min", PointJson(box.min)}, {"max", PointJson(box.max)}});
  }
  return {{"points", std::move(points)},
          {"parts", std::move(parts)},
          {"envelopes", std::move(envelopes)},
          {"wheel_radius_mm", scene.wheel_radius}};
}

// `mechanism` with a travel step coarse enough for at most kMaxPagePositions positions (a page of
// a million would hold gigabytes); itself when its own step is.
Mechanism OnPageGrid(const Mechanism& mechanism) {
  const std::size_t positions = TravelGrid::FromRange(mechanism.description().travel).size();
  if (positions <= kMaxPagePositions) return mechanism;
  MechanismDescription coarse = mechanism.description();
  coarse.travel.step *= std::ceil(static_cast<double>(positions) / kMaxPagePositions);
  return Mechanism(std::move(coarse));
}

// One design swept: its frames (every point, flat, 0.001 mm) and every channel's curve. Throws
// InputError "SOURCE: mechanism_file: ..." for a mechanism of more than kMaxPagePoints points.
json DesignJson(const std::string& label, const Mechanism& file, const std::string& source,
                json* topology, json* channels) {
  const Mechanism mechanism = OnPageGrid(file);
  const TravelAnalysis analysis = AnalyzeTravel(mechanism, {.with_channels = true});
  json design = {{"label", label}, {"complete", analysis.complete()}};
  if (!analysis.complete()) design["failure"] = analysis.failure();
  if (!analysis.design_solved()) {
    design["travel"] = json::array();
    return design;
  }
  const MechanismScene scene = SceneOf(mechanism, analysis.sweep);
  if (scene.points.size() > kMaxPagePoints) {
    throw InputError(source + ": mechanism_file: " + std::to_string(scene.points.size()) +
                     " points to draw, more than the " + std::to_string(kMaxPagePoints) +
                     " a page holds");
  }
  if (topology->is_null()) *topology = TopologyJson(scene);
  json frames = json::array();
  for (const std::vector<Vec3>& frame : scene.frames) {
    json flat = json::array();
    for (const Vec3& p : frame) {
      for (int k = 0; k < 3; ++k) flat.push_back(Rounded(p[k], 1e3));
    }
    frames.push_back(std::move(flat));
  }
  json wheel = json::array();
  for (const SceneWheel& w : scene.wheel) {
    wheel.push_back(
        {{"centre", PointJson(w.centre)},
         {"axis", {Rounded(w.axis.x(), 1e6), Rounded(w.axis.y(), 1e6), Rounded(w.axis.z(), 1e6)}}});
  }
  json curves = json::object();
  for (const CurvesColumn& column : CurvesColumns(*analysis.channels)) {
    if (column.name == "iterations" || column.name == "max_residual_mm") continue;
    curves[column.name] = Numbers(column.values, 1e9);
    if (!channels->contains(column.name)) (*channels)[column.name] = {{"unit", column.unit}};
  }
  for (const Channel& c : analysis.channels->channels) {
    (*channels)[c.name]["definition"] = c.definition;
  }
  design["travel"] = Numbers(scene.travel, 1e9);
  design["frames"] = std::move(frames);
  design["wheel"] = std::move(wheel);
  design["curves"] = std::move(curves);
  json joint_list = json::array();
  for (const ChassisJointInfo& j : mechanism.chassis_joints())
    joint_list.push_back(PointJson(j.position));
  design["joints"] = std::move(joint_list);
  return design;
}

// A table of `entries` (objects the record reader checked): a row per entry, a column per one of
// `fields` that some entry gives, in `fields`' order; `first` heads the rows' own column.
json FieldTable(const std::string& title, const std::string& first, const json& entries,
                const std::vector<std::string>& fields, bool keyed) {
  std::vector<std::string> columns;
  for (const std::string& field : fields) {
    const bool given = std::any_of(entries.begin(), entries.end(),
                                   [&](const json& entry) { return entry.contains(field); });
    if (given) columns.push_back(field);
  }
  json rows = json::array();
  for (const auto& [name, entry] : entries.items()) {
    json row = keyed ? json::array({name}) : json::array();
    for (const std::string& c : columns) row.push_back(entry.value(c, json(nullptr)));
    rows.push_back(std::move(row));
  }
  if (keyed) columns.insert(columns.begin(), first);
  return {{"title", title}, {"columns", columns}, {"rows", std::move(rows)}};
}

// Per chassis joint: where it is in each design, how far it moved, how much of its envelope it
// uses (the largest |offset from the box's centre| / half width over x, y, z, in %; > 100:
// outside).
json JointsTable(const Mechanism& mechanism, const std::vector<ResultDesign>& designs) {
  json columns = {"joint", "x mm", "y mm", "z mm"};
  for (const ResultDesign& d : designs) {
    for (const char* axis : {"x", "y", "z"}) columns.push_back(d.label + ": " + axis + " mm");
    columns.push_back(d.label + ": moved mm");
    columns.push_back(d.label + ": envelope use %");
  }
  if (designs.empty()) columns.push_back("envelope use %");
  json rows = json::array();
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const auto use = [&info](const Vec3& p) -> json {
      if (!info.envelope.IsBounded()) return nullptr;
      const Vec3 centre = (info.envelope.min + info.envelope.max) / 2.0;
      const Vec3 half = (info.envelope.max - info.envelope.min) / 2.0;
      double worst = 0.0;
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, half[k] > 0.0 ? std::abs(p[k] - centre[k]) / half[k] * 100.0
                                              : (p[k] == centre[k] ? 0.0 : 1e9));
      }
      return Rounded(worst, 10.0);
    };
    json row = {info.id, Rounded(info.position.x(), 1e3), Rounded(info.position.y(), 1e3),
                Rounded(info.position.z(), 1e3)};
    for (const ResultDesign& d : designs) {
      for (int k = 0; k < 3; ++k) row.push_back(Rounded(d.joints[j][k], 1e3));
      row.push_back(Rounded((d.joints[j] - info.position).norm(), 1e3));
      row.push_back(use(d.joints[j]));
    }
    if (designs.empty()) row.push_back(use(info.position));
    rows.push_back(std::move(row));
  }
  return {{"title", "chassis joints"}, {"columns", std::move(columns)}, {"rows", std::move(rows)}};
}

// Per criterion: its largest |variation| over the travel in each design (the curves' own).
json VariationTable(const json& designs) {
  json columns = {"criterion"};
  for (const json& d : designs)
    columns.push_back(d["label"].get<std::string>() + ": max |variation|");
  json rows = json::array();
  for (const std::string_view name : kCriteriaColumns) {
    json row = {std::string(name)};
    for (const json& d : designs) {
      double worst = 0.0;
      bool any = false;
      if (d.contains("curves") && d["curves"].contains(name)) {
        for (const json& v : d["curves"][std::string(name)]) {
          if (v.is_number()) worst = std::max(worst, std::abs(v.get<double>())), any = true;
        }
      }
      row.push_back(any ? json(Rounded(worst, 1e6)) : json(nullptr));
    }
    rows.push_back(std::move(row));
  }
  return {{"title", "largest variation over the travel"},
          {"columns", std::move(columns)},
          {"rows", std::move(rows)}};
}

// The record's top-level scalars, for the page's summary.
json Summary(const json& top) {
  json summary = json::array();
  for (const auto& [key, value] : top.items()) {
    if (key == "mechanism_file" || !value.is_primitive()) continue;
    summary.push_back({key, value});
  }
  return summary;
}

}  // namespace

json RecordTables(const ResultRecord& record) {
  json tables = json::array();
  if (const auto it = record.json.find("criteria"); it != record.json.end()) {
    tables.push_back(FieldTable(
        "criteria, as the " + std::string(ToString(record.command)) + " record gives them",
        "criterion", *it, CriterionFields(record.command), /*keyed=*/true));
  }
  tables.push_back(JointsTable(record.mechanism, record.designs));
  if (record.command == ResultCommand::kPareto) {
    std::vector<std::string> fields = {"design", "origin"};
    fields.insert(fields.end(), record.objectives.begin(), record.objectives.end());
    tables.push_back(FieldTable("the Pareto front", "", record.json.at("front"), fields,
                                /*keyed=*/false));
  }
  return tables;
}

json ReportData(const ResultRecord& record) {
  json topology;
  json channels = json::object();
  json designs = json::array();
  designs.push_back(DesignJson(record.designs.empty() ? "design" : "initial", record.mechanism,
                               record.path, &topology, &channels));
  for (const ResultDesign& d : record.designs) {
    std::optional<Mechanism> mechanism;
    try {
      mechanism.emplace(WithChassisJoints(record.mechanism, d.joints));
    } catch (const InputError& e) {
      designs.push_back({{"label", d.label},
                         {"complete", false},
                         {"travel", json::array()},
                         {"failure", std::string("not a valid mechanism: ") + e.what()}});
      continue;
    }
    designs.push_back(DesignJson(d.label, *mechanism, record.path, &topology, &channels));
  }
  json order = json::array();
  for (const std::string_view c : kCriteriaColumns) {
    if (channels.contains(c)) order.push_back(std::string(c));
  }
  for (const auto& [name, channel] : channels.items()) {
    if (std::find(kCriteriaColumns.begin(), kCriteriaColumns.end(), name) ==
            kCriteriaColumns.end() &&
        name != "travel_mm") {
      order.push_back(name);
    }
  }
  json tables = json::array({VariationTable(designs)});
  for (json& table : RecordTables(record)) tables.push_back(std::move(table));
  json data = {{"title", record.mechanism.name() + ": " + std::string(ToString(record.command))},
               {"command", std::string(ToString(record.command))},
               {"mechanism", record.mechanism.name()},
               {"source", std::filesystem::path(record.path).filename().string()},
               {"summary", Summary(record.json)},
               {"channels", std::move(channels)},
               {"channel_order", std::move(order)},
               {"topology", std::move(topology)},
               {"designs", std::move(designs)},
               {"tables", std::move(tables)}};
  const TravelRange& file = record.mechanism.description().travel;
  const double step = OnPageGrid(record.mechanism).description().travel.step;
  if (step != file.step) {
    data["note"] = "drawn every " + std::to_string(step) + " mm of travel: the file's step of " +
                   std::to_string(file.step) + " mm gives more than " +
                   std::to_string(kMaxPagePositions) + " positions";
  }
  return data;
}

std::string ReportPage(const json& data, std::string_view page_template) {
  const std::size_t at = page_template.find(kReportDataPlaceholder);
  if (at == std::string_view::npos ||
      page_template.find(kReportDataPlaceholder, at + 1) != std::string_view::npos) {
    throw std::invalid_argument("ReportPage: the template must hold its placeholder once");
  }
  const std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(text.size() + text.size() / 16);
  for (const char c : text) {
    switch (c) {
      case '<':
        escaped += "\\u003c";
        break;
      case '>':
        escaped += "\\u003e";
        break;
      case '&':
        escaped += "\\u0026";
        break;
      default:
        escaped += c;
    }
  }
  std::string page(page_template.substr(0, at));
  page += escaped;
  page += page_template.substr(at + kReportDataPlaceholder.size());
  return page;
}

ReportOutcome WriteHtmlReport(const std::string& result_path, const std::string& template_path,
                              const std::string& html_path) {
  const ResultRecord record = ReadResult(result_path);
  const std::string page_template = ReadInputFile(template_path, "report page template");
  const json data = ReportData(record);
  std::string page;
  try {
    page = ReportPage(data, page_template);
  } catch (const std::invalid_argument&) {
    throw InputError(template_path + ": not the report's page template: no single " +
                     std::string(kReportDataPlaceholder));
  }
  WriteOutputFile(html_path, page);
  ReportOutcome outcome;
  for (const json& d : data["designs"]) {
    if (!d["complete"].get<bool>()) {
      outcome.incomplete.push_back(d["label"].get<std::string>() + ": " +
                                   d["failure"].get<std::string>());
    }
  }
  return outcome;
}

}  // namespace suspopt
