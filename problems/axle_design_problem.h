// An axle's design as one least-squares problem (docs/axles.md "Optimising an axle"): the points
// of both corners and of the bars as parameters inside their envelopes, the residuals the weighted
// deviations of chosen columns of the axle's bump, roll and steer tables from their targets.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "core/kinematics/axle_design.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/mechanism_description.h"
#include "core/kinematics/newton_sweep.h"
#include "core/opt/problem.h"

namespace suspopt {

// The sweeps a target reads: AxlePath's bump (both wheels), roll (opposite travels) and steer.
enum class AxleSweepKind { kBump, kRoll, kSteer };
inline constexpr std::array<AxleSweepKind, 3> kAxleSweepKinds{
    AxleSweepKind::kBump, AxleSweepKind::kRoll, AxleSweepKind::kSteer};
std::string_view NameOf(AxleSweepKind kind);  // "bump", "roll", "steer"
std::optional<AxleSweepKind> AxleSweepKindNamed(std::string_view name);

// What a column is aimed at, row by row of its sweep.
enum class AxleTargetKind {
  kValue,    // `value` at every row (a motion ratio of 0.8)
  kDesign,   // the design row's value at every row of the same table: no change (no roll steer)
  kInitial,  // the initial design's curve (hold it)
  kProportional,  // `offset` + `value` × column `of` of the same table (bar twist per degree of
                  // roll; a motion ratio rising along the travel)
  kMeasured,      // the column of the same name in measured table `measured`, row by row
};

struct AxleTarget {
  AxleSweepKind sweep = AxleSweepKind::kBump;
  std::string column;  // an AxleTable column: "coilover_motion_ratio_left", "toe_deg_right", ...
  AxleTargetKind kind = AxleTargetKind::kValue;
  double value = 0.0;
  std::string of = {};  // kProportional's column
  double offset = 0.0;  // kProportional's constant
  int measured = -1;    // kMeasured: an index into AxleDesignSpec::measured (its rows the sweep)
  // The residual's unit, in the column's unit; unset: AxleColumnTolerance.
  std::optional<double> tolerance = std::nullopt;
  double weight = 1.0;
};

// A target as typed: "SWEEP:COLUMN=AIM" or "SWEEP:COLUMN=AIM/TOLERANCE", SWEEP one of bump, roll,
// steer, AIM a number (kValue), "design" (kDesign), "initial" (kInitial), "NUMBER*COLUMN" or
// "NUMBER+NUMBER*COLUMN" (kProportional; also with '-'): "bump:coilover_motion_ratio_left=0.6",
// "roll:toe_deg_left=design", "roll:arb_twist_deg=-8*roll_deg/0.5",
// "bump:coilover_motion_ratio_left=-0.6-0.001*travel_mm_left". Throws InputError (key "target")
// naming the item and what was expected; the column is checked against the axle later
// (AxleDesignProblem).
AxleTarget ParseAxleTarget(std::string_view text);

// Whether an axle table's column is one of its sweep's inputs (travel_mm_left, travel_mm_right,
// rack_mm) or a corner's solver record (rack_mm_SIDE, iterations_SIDE, max_residual_mm_SIDE):
// what a target does not aim at.
bool IsAxleInputOrRecord(std::string_view column);

// The plausibility limits of what an axle's targets say (docs/robustness.md): a tolerance and a
// move tolerance at least kMinAxleTolerance (in the column's unit, mm); an aim, an offset and a
// measured value within ±360 deg, ±1e6 N/mm or N·m/deg and ±kMaxAxleAim in the other units; a
// factor within ±kMaxAxleFactor, a weight in (0, kMaxAxleFactor], a move tolerance within
// kMaxAxleFactor mm.
inline constexpr double kMinAxleTolerance = 1e-9;
inline constexpr double kMaxAxleAim = 1e9;
inline constexpr double kMaxAxleFactor = 1e5;
// A target no varied coordinate moves by this many tolerances across its box (to first order) is
// refused: nothing the optimisation does can change it.
inline constexpr double kMinTargetReach = 1e-3;

// The default tolerance of a column by its unit: 1 mm, 0.1 deg, 0.01 mm/mm (a motion ratio, a
// rate of one length to the travel), 0.001 deg/mm, 1 N/mm, 10 N·m/deg, 1 %. nullopt for the
// columns that are not targets (iterations, residuals: no unit of the list).
std::optional<double> AxleColumnTolerance(std::string_view unit);

// The travels and the rack each sweep spans (mm; the design position inside).
struct AxleSweepRanges {
  TravelRange bump{-40.0, 40.0, 4.0};
  TravelRange roll{-40.0, 40.0, 4.0};  // the left wheel's travel; the right's is its opposite
  TravelRange steer{-30.0, 30.0, 5.0};
};

// Curves measured on an axle (a K&C rig's, or another axle's `analyze --out`): the table's rows
// are the sweep (AxleSweepOf: travel_mm_left, travel_mm_right, rack_mm), its other columns the
// curves (MeasuredTargets).
struct MeasuredAxleCurves {
  CsvTable table;
  AxlePath path;
};
// `table` read as measured curves. Throws ReadAxleSweepTable's errors.
MeasuredAxleCurves MeasuredCurvesOf(CsvTable table);

// One kMeasured target per column of `curves` besides the inputs (travel_mm_left, travel_mm_right,
// rack_mm) and the solver's record an axle's `analyze --out` holds (rack_mm_SIDE, iterations_SIDE,
// max_residual_mm_SIDE), with index `measured`: such a table reads back whole.
std::vector<AxleTarget> MeasuredTargets(const MeasuredAxleCurves& curves, int measured);

// A design coordinate: point `ref`'s coordinate `axis` with its bounds.
struct AxleDesignCoordinate {
  AxlePointRef ref;
  int axis = 0;
  double start = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

struct AxleDesignSpec {
  std::vector<AxleTarget> targets = {};
  // The groups of points that move (every free coordinate of each point).
  std::vector<AxlePointGroup> groups = {kAxlePointGroups.begin(), kAxlePointGroups.end()};
  // Each moving point's envelope: a link joint's the synthesis block gives, else a box of
  // ±half_width_mm around its position.
  double half_width_mm = 20.0;
  // With a value, every coordinate adds the residual (x − design)/move_tolerance_mm: among the
  // designs that meet the targets alike (an axle has more points than most targets fix), the
  // least moved one. 0: none.
  double move_tolerance_mm = 0.0;
  AxleSweepRanges ranges = {};
  std::vector<MeasuredAxleCurves> measured = {};  // kMeasured targets' tables
  NewtonOptions newton = {};
  // Where a solve starts, one value per coordinate (a Pareto polish's start); empty: the design.
  // The envelopes stay those around the design.
  Eigen::VectorXd start = {};
};

// One target's table column and its aim, at the problem's start or at any design.
struct AxleTargetCurve {
  std::vector<double> input = {};     // the sweep's own input per row: the left travel, or the rack
  std::vector<double> achieved = {};  // the column
  std::vector<double> target = {};
};

// A target's deviation over its rows, in its tolerance (rms) and in its column's unit (max).
struct AxleTargetDeviation {
  double rms = 0.0;
  double max_abs = 0.0;
};

// Minimises ½ Σ ((achieved − target)/tolerance · √weight)² over every target's rows (and, with
// a move tolerance, ½ Σ ((x − x_design)/move_tolerance)² over the coordinates). Parameters:
// the free coordinates of every point of spec.groups (ForEachAxlePoint's order), bounded by their
// envelopes. Residuals(x) builds the axle (AxleDesign::Build), sweeps the targets' sweeps and reads
// their tables; a design that is not a valid axle or does not reach every position is outside the
// domain (false). No derivatives: the rate columns would need the pose's second derivatives with
// respect to the points; solvers that need them take CentralDifferenceProblem's
// (problems/central_difference_problem.h). Thread safety: kConstant (evaluations share nothing).
class AxleDesignProblem final : public Problem {
 public:
  // Throws InputError (key "target" or "vary") for no target, a column the axle's table does not
  // hold or that is not a target (AxleColumnTolerance, IsAxleInputOrRecord), a proportional
  // target's missing column, a steer target on an axle without a rack, a measured table that
  // moves the rack of an axle without one, an aim, factor, offset, tolerance or weight outside
  // the limits above, no coordinate to move, a measured column that is not the axle's or holds a
  // value outside the limits ("FILE:LINE: COLUMN: what"); the sweeps' errors when the initial
  // design does not reach every position (key "sweep"); a move tolerance that is not 0 or within
  // [kMinAxleTolerance, kMaxAxleAim] (key "move_tolerance").
  AxleDesignProblem(AxleDesign design, AxleDesignSpec spec);

  std::string name() const override;
  int parameter_count() const override { return static_cast<int>(coordinates_.size()); }
  Eigen::VectorXd start() const override;
  int residual_count() const override { return residual_count_; }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;

  const std::vector<AxleDesignCoordinate>& coordinates() const { return coordinates_; }
  const AxleDesignSpec& spec() const { return spec_; }
  const AxleDesign& initial() const { return design_; }
  // The design at x (every coordinate set, Reconcile applied); not validated.
  AxleDesign DesignAt(const Eigen::VectorXd& x) const;
  // Every target's curve at x, in spec().targets' order; nullopt outside the domain.
  std::optional<std::vector<AxleTargetCurve>> Curves(const Eigen::VectorXd& x) const;
  // "bump:toe_deg_left", or for a measured target "FILE:toe_deg_left" (the table's file name).
  std::string target_name(std::size_t t) const;
  // Each curve's deviation from its aim (Curves' order): the RMS of (achieved − target)/tolerance
  // over its rows (the weights ignored) and the largest |achieved − target|.
  std::vector<AxleTargetDeviation> Deviations(const std::vector<AxleTargetCurve>& curves) const;
  // Target t's rows (its sweep's positions).
  std::size_t rows(std::size_t t) const { return initial_curves_.at(t).size(); }
  // Each target's tolerance in force.
  const std::vector<double>& tolerances() const { return tolerances_; }
  // The targets (indices into spec().targets) that no coordinate moves by kMinTargetReach
  // tolerances across its box, by `jacobian` (residual_count() × parameter_count(), at the
  // start: CentralDifferenceProblem's). A measured table's columns are not judged: every one is
  // fitted, the constant ones (a bump table's roll_deg) too. Throws std::invalid_argument for
  // another size.
  std::vector<std::size_t> UnmovedTargets(const Eigen::MatrixXd& jacobian) const;

 private:
  // The constructor's steps: the sweeps the targets read (and each target's), one target's
  // checks against its initial table, the coordinates of the points varied.
  void AddSweeps(const AxleMechanism& axle);
  void AddTarget(std::size_t t, const AxleTable& table);
  void AddCoordinates(const AxleMechanism& axle);
  // The tables of the sweeps the targets read, at `design`; nullopt outside the domain.
  std::optional<std::vector<AxleTable>> Tables(const AxleDesign& design) const;
  std::optional<std::vector<AxleTargetCurve>> CurvesOf(const std::vector<AxleTable>& tables) const;

  // A sweep some target reads: bump, roll, steer (in kAxleSweepKinds' order), then each measured
  // table's.
  struct Sweep {
    AxlePath path;
    std::string input;  // the column its rows run along: travel_mm_left, or rack_mm
  };

  AxleDesign design_;
  AxleDesignSpec spec_;
  std::vector<AxleDesignCoordinate> coordinates_;
  std::vector<Sweep> sweeps_;
  std::vector<std::size_t> target_sweep_;  // per target, its index into sweeps_
  std::vector<double> tolerances_;
  std::vector<std::vector<double>> initial_curves_;  // per target, for kInitial
  int residual_count_ = 0;
};

}  // namespace suspopt
