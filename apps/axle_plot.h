// An axle's sweep drawn in panels (`analyze AXLE --sweep KIND --plot STEM`): each side's camber
// and toe, the roll centre, the bar's twist and the heave link, the roll stiffness, against the
// sweep's own input (roll_deg for a roll, the left wheel's travel for a bump, the rack for a steer,
// the row for a table).
#pragma once

#include <string>

#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"

namespace suspopt::cli {

// Writes STEM.svg, STEM.png and STEM.gp (PlotCurvePanels). Throws as PlotCurvePanels does.
void PlotAxleSweep(const std::string& name, const AxlePath& path, const AxleTable& table,
                   const std::string& path_stem);

}  // namespace suspopt::cli
