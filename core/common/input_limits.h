// Plausibility limits on what a mechanism file (or a program's MechanismDescription) may hold.
// Values outside them are refused with an error that names the key: they are typos or hostile
// input, never a suspension, and letting them through turns tables and solvers into garbage.
// The README ("Robustness and security") states the same numbers.
#pragma once

#include <cstddef>

namespace suspopt::limits {

// Largest input file the readers accept (mechanism files, NIST datasets): 16 MiB. A real
// mechanism file is a few kB; the limit bounds the parser's time and memory.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

// |coordinate| of any point (wheel, carrier, chassis, envelope box), mm.
inline constexpr double kMaxCoordinateMm = 1e5;
// Wheel radius: 0 < r ≤ this, mm.
inline constexpr double kMaxWheelRadiusMm = 1e4;
// |travel from|, |travel to|, mm.
inline constexpr double kMaxTravelMm = 1e4;
// The most positions a sweep has: a travel range's grid, an axle's table of rows (each position
// holds about 2.5 kB of poses and channels: 10⁶ of them 2.5 GB).
inline constexpr std::size_t kMaxSweepPositions = 1000000;
// |angle| of a target curve (toe, camber, caster, ...), deg.
inline constexpr double kMaxAngleDeg = 360.0;
// Vehicle dimensions (wheelbase, centre-of-gravity height, track): this ≤ value ≤
// kMaxCoordinateMm, mm.
inline constexpr double kMinVehicleDimensionMm = 50.0;
// A spring rate beyond this (N/mm; a stiff race spring is a few hundred) is a typo or a unit error.
inline constexpr double kMaxSpringRateNPerMm = 1e6;
// The same for a torsion bar's rate, N·m/deg (an anti-roll bar's is a few hundred).
inline constexpr double kMaxTorsionRateNmPerDeg = 1e6;
// Envelope half widths: 0 ≤ h ≤ this, mm.
inline constexpr double kMaxHalfWidthMm = 1e5;

// The envelope the optimisation commands give a chassis joint that the file gives none: a box of
// ± this around its design position, mm (docs/optimisation.md "Envelopes").
inline constexpr double kDefaultEnvelopeHalfWidthMm = 50.0;

// The largest dense derivative a solve holds: 2^27 doubles (1 GiB) in the Jacobian of the
// residuals or of the constraints, or in the Hessian. Every solver's derivatives are dense; a
// larger problem is refused before anything is allocated, where the solvers' own copies of it
// would exhaust the memory of a workstation.
inline constexpr double kMaxDenseDerivativeDoubles = 134217728.0;

// A fit's options (optimize, identify; the command line and the Python module): iterations per
// solve, random starts, and where a robust loss starts (in tolerances).
inline constexpr int kMaxFitIterations = 100000;
inline constexpr int kMaxRandomStarts = 10000;
inline constexpr double kMinLossScale = 1e-3;
inline constexpr double kMaxLossScale = 1e3;

// Names of links, chassis joints, carrier points, dampers: 1 to this many bytes.
inline constexpr std::size_t kMaxNameBytes = 64;
// The mechanism's own name: 1 to this many bytes of printable UTF-8.
inline constexpr std::size_t kMaxMechanismNameBytes = 128;

}  // namespace suspopt::limits
