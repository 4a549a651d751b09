#include "apps/axle_plot.h"

#include <utility>
#include <vector>

#include "apps/curve_plot.h"

namespace suspopt::cli {
namespace {

constexpr const char* kLeftStyle = "lw 2 lc rgb '#1f77b4'";
constexpr const char* kRightStyle = "lw 2 dt 2 lc rgb '#d62728'";

// The panel of a per-side column: the left and the right corner's curves.
CurvePanel Sides(const AxleTable& table, const std::string& stem, std::string title,
                 std::string unit) {
  return CurvePanel{
      .title = std::move(title),
      .unit = std::move(unit),
      .series = {
          {.label = "left", .values = table.column(stem + "_left").values, .style = kLeftStyle},
          {.label = "right",
           .values = table.column(stem + "_right").values,
           .style = kRightStyle}}};
}

CurvePanel One(const AxleColumn& column, std::string title) {
  return CurvePanel{
      .title = std::move(title),
      .unit = column.unit,
      .series = {{.label = column.name, .values = column.values, .style = kLeftStyle}}};
}

bool Has(const AxleTable& table, const std::string& name) {
  for (const AxleColumn& c : table.columns) {
    if (c.name == name) return true;
  }
  return false;
}

}  // namespace

void PlotAxleSweep(const std::string& name, const AxlePath& path, const AxleTable& table,
                   const std::string& path_stem) {
  std::vector<double> x;
  std::string x_label;
  if (path.kind == "roll" || path.kind == "roll_deg") {
    x = table.column("roll_deg").values;
    x_label = "body roll [deg] (+ = the left side rises)";
  } else if (path.kind == "bump") {
    x = table.column("travel_mm_left").values;
    x_label = "both wheels' travel [mm] (+ = bump)";
  } else if (path.kind == "steer") {
    x = table.column("rack_mm").values;
    x_label = "rack [mm]";
  } else {
    for (std::size_t i = 0; i < table.size(); ++i) x.push_back(static_cast<double>(i + 1));
    x_label = "row of the sweep table";
  }
  std::vector<CurvePanel> panels{
      Sides(table, "camber_deg", "camber (+ = top of the wheel outboard)", "deg"),
      Sides(table, "toe_deg", "toe (+ = toe-in)", "deg"),
      One(table.column("roll_centre_height_mm"), "roll centre height above the road"),
      One(table.column("roll_centre_lateral_mm"), "roll centre lateral (+ = to the left)")};
  for (const AxleColumn& c : table.columns) {
    if (c.name.ends_with("_twist_deg")) panels.push_back(One(c, "anti-roll bar twist"));
    if (c.name.ends_with("_heave_angle_deg")) panels.push_back(One(c, "T-bar heave angle"));
    if (c.name.ends_with("_length_mm") && !c.name.ends_with("_left") && !c.name.ends_with("_right"))
      panels.push_back(One(c, "heave link length"));
  }
  if (Has(table, "roll_stiffness_nm_per_deg")) {
    panels.push_back(One(table.column("roll_stiffness_nm_per_deg"), "roll stiffness"));
  }
  PlotCurvePanels(name + ": axle " + path.kind + " sweep", x, panels, path_stem, x_label);
}

}  // namespace suspopt::cli
