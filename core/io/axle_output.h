// Writers for an axle's sweep (`suspopt analyze AXLE --sweep`, docs/axles.md).
#pragma once

#include <iosfwd>
#include <string>

#include "core/common/error.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"

namespace suspopt {

// One CSV row per position of the table, every column (AxleTable's order) at 12 significant
// digits, iterations as integers.
void WriteAxleCsv(const AxleTable& table, std::ostream& out);

// CSV, or with a ".json" path the columns as arrays (inf as null) with the axle's name, the
// sweep's kind and record and each column's unit and definition; written atomically
// (WriteOutputFile; throws OutputError).
void WriteAxleFile(const std::string& path, const AxleMechanism& axle, const AxleSweepData& sweep,
                   const AxleTable& table);

// The terminal's table: the inputs, roll, heave, track, roll centre, each side's camber and toe,
// and the bar's twist, heave link and roll stiffness where the axle has them; one row every
// `every` positions and the last.
void WriteAxleSummary(const AxleTable& table, std::size_t every, std::ostream& out);

}  // namespace suspopt
