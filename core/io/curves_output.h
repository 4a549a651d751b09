// Writers for the kinematic curves of `suspopt analyze` (docs/cli.md "analyze").
#pragma once

#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// One CSV row per solved position: first travel_mm (then rack_mm with a steering rack), toe_deg,
// camber_deg, d_toe_deg, d_camber_deg, d_track_mm, d_wheelbase_mm, wheel_center_{x,y,z}_mm,
// contact_{x,y,z}_mm, max_residual_mm, iterations — then the table's other channels in registry
// order (values, the paper's own among them, first-order, rates).
void WriteCurvesCsv(const ChannelTable& table, std::ostream& out);

// The columns WriteCurvesCsv writes, in its order, each with its unit ("" for iterations) and
// every row's value at full precision: what the Python module's analyze returns.
struct CurvesColumn {
  std::string name;
  std::string unit;
  std::vector<double> values;
};
std::vector<CurvesColumn> CurvesColumns(const ChannelTable& table);

// The same columns as arrays, plus the mechanism name, the sweep's reached range and status, and
// each column's unit and definition.
nlohmann::json CurvesToJson(const Mechanism& mechanism, const SweepData& sweep,
                            const ChannelTable& table);
// Without the sweep's record: a table gathered from several sweeps (a rack sweep, a grid).
nlohmann::json CurvesToJson(const Mechanism& mechanism, const ChannelTable& table);

// CSV (WriteCurvesCsv), or JSON (CurvesToJson, with the sweep's record unless `sweep` is null)
// when `path` ends in ".json", written atomically (WriteOutputFile; throws OutputError).
void WriteCurvesFile(const std::string& path, const Mechanism& mechanism, const SweepData* sweep,
                     const ChannelTable& table);

// A fixed-width table for people, in the conventions of docs/conventions.md: every `every_mm` of
// travel (and the ends), then the largest variation of each criterion over the travel.
void WriteCurvesTable(const Mechanism& mechanism, const KinematicCurves& curves, double every_mm,
                      std::ostream& out);

}  // namespace suspopt
