#include "core/curves_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace suspopt {
namespace {

constexpr const char* kColumns[] = {"travel_mm",
                                    "toe_deg",
                                    "camber_deg",
                                    "d_toe_deg",
                                    "d_camber_deg",
                                    "dE_mm",
                                    "dL_mm",
                                    "wheel_center_x_mm",
                                    "wheel_center_y_mm",
                                    "wheel_center_z_mm",
                                    "contact_x_mm",
                                    "contact_y_mm",
                                    "contact_z_mm",
                                    "toe_in_deg",
                                    "camber_conv_deg",
                                    "max_residual_mm",
                                    "iterations"};
constexpr std::size_t kColumnCount = std::size(kColumns);

std::array<double, kColumnCount> Row(const KinematicCurves& c, std::size_t i) {
  const WheelKinematics& w = c.wheel[i];
  return {c.travel[i],
          w.delta * kDegPerRad,
          w.gamma * kDegPerRad,
          c.d_delta[i] * kDegPerRad,
          c.d_gamma[i] * kDegPerRad,
          c.dE[i],
          c.dL[i],
          w.wheel_center.x(),
          w.wheel_center.y(),
          w.wheel_center.z(),
          w.contact.x(),
          w.contact.y(),
          w.contact.z(),
          w.toe_in * kDegPerRad,
          w.camber * kDegPerRad,
          c.max_residual_mm[i],
          static_cast<double>(c.iterations[i])};
}

// Rounds what would print as −0 to 0 at `decimals` decimals.
double Printable(double v, int decimals) {
  return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
}

}  // namespace

void WriteCurvesCsv(const KinematicCurves& curves, std::ostream& out) {
  for (std::size_t k = 0; k < kColumnCount; ++k) out << (k ? "," : "") << kColumns[k];
  out << "\n";
  char buffer[32];
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto row = Row(curves, i);
    for (std::size_t k = 0; k < kColumnCount; ++k) {
      if (k + 1 == kColumnCount) {
        std::snprintf(buffer, sizeof buffer, "%d", curves.iterations[i]);
      } else {
        std::snprintf(buffer, sizeof buffer, "%.12g", row[k]);
      }
      out << (k ? "," : "") << buffer;
    }
    out << "\n";
  }
}

nlohmann::json CurvesToJson(const Mechanism& mechanism, const SweepData& sweep,
                            const KinematicCurves& curves) {
  nlohmann::json columns = nlohmann::json::object();
  for (std::size_t k = 0; k < kColumnCount; ++k) {
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t i = 0; i < curves.size(); ++i) {
      if (k + 1 == kColumnCount) {
        values.push_back(curves.iterations[i]);
      } else {
        values.push_back(Row(curves, i)[k]);
      }
    }
    columns[kColumns[k]] = std::move(values);
  }
  return {
      {"mechanism", mechanism.name()},
      {"complete", sweep.complete()},
      {"reached_mm", {sweep.grid.travel[sweep.first_solved], sweep.grid.travel[sweep.last_solved]}},
      {"requested_mm", {sweep.grid.travel.front(), sweep.grid.travel.back()}},
      {"status", sweep.complete() ? std::string("complete") : sweep.Describe()},
      {"positions", curves.size()},
      {"columns", std::move(columns)}};
}

void WriteCurvesTable(const Mechanism& mechanism, const KinematicCurves& curves, double every_mm,
                      std::ostream& out) {
  char line[256];
  out << mechanism.name() << ": kinematic functions over the wheel travel\n";
  std::snprintf(line, sizeof line, "%9s %10s %10s %9s %9s %10s %10s %11s %9s\n", "travel", "d_toe",
                "d_camber", "dE", "dL", "toe_in", "camber", "max_resid", "newton");
  out << line;
  std::snprintf(line, sizeof line, "%9s %10s %10s %9s %9s %10s %10s %11s %9s\n", "mm", "deg", "deg",
                "mm", "mm", "deg", "deg", "mm", "iter");
  out << line;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const double t = curves.travel[i];
    const double phase = std::remainder(t, every_mm);
    if (i != 0 && i + 1 != curves.size() && std::abs(phase) > 1e-9) continue;
    const WheelKinematics& w = curves.wheel[i];
    std::snprintf(
        line, sizeof line, "%9.2f %10.4f %10.4f %9.3f %9.3f %10.4f %10.4f %11.2e %9d\n", t,
        Printable(curves.d_delta[i] * kDegPerRad, 4), Printable(curves.d_gamma[i] * kDegPerRad, 4),
        Printable(curves.dE[i], 3), Printable(curves.dL[i], 3), Printable(w.toe_in * kDegPerRad, 4),
        Printable(w.camber * kDegPerRad, 4), curves.max_residual_mm[i], curves.iterations[i]);
    out << line;
  }
  std::snprintf(
      line, sizeof line,
      "max |variation|: toe %.4f deg, camber %.4f deg, track %.3f mm, wheelbase %.3f mm\n",
      MaxAbsVariation(curves.d_delta) * kDegPerRad, MaxAbsVariation(curves.d_gamma) * kDegPerRad,
      MaxAbsVariation(curves.dE), MaxAbsVariation(curves.dL));
  out << line;
}

}  // namespace suspopt
