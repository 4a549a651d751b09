#include "problems/axle_design_problem.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/axle_sweep_table.h"
#include "core/kinematics/axle_mechanism.h"

namespace suspopt {
namespace {

AxlePath PathOf(AxleSweepKind kind, const AxleSweepRanges& ranges) {
  switch (kind) {
    case AxleSweepKind::kBump:
      return AxlePath::Bump(ranges.bump);
    case AxleSweepKind::kRoll:
      return AxlePath::Roll(ranges.roll);
    case AxleSweepKind::kSteer:
      return AxlePath::Steer(ranges.steer);
  }
  throw std::logic_error("unknown axle sweep kind");
}

// The column a sweep's rows run along, for tables and plots.
std::string_view InputColumn(AxleSweepKind kind) {
  return kind == AxleSweepKind::kSteer ? "rack_mm" : "travel_mm_left";
}

const AxleColumn* FindColumn(const AxleTable& table, std::string_view name) {
  for (const AxleColumn& column : table.columns) {
    if (column.name == name) return &column;
  }
  return nullptr;
}

std::string Describe(const AxleTarget& target) {
  return std::string(NameOf(target.sweep)) + ":" + target.column;
}

// A number as a message shows it: the shortest form that reads back (1e+308, 1e-320, 360).
std::string Shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The largest |aim| of a column of `unit`: the corner's ±360 deg, the spring and bar rates' for
// rates, kMaxAxleAim for lengths (an instant centre of nearly parallel links lies kilometres
// away), ratios and percentages.
double AxleAimLimit(std::string_view unit) {
  if (unit == "deg") return limits::kMaxAngleDeg;
  if (unit == "N/mm") return limits::kMaxSpringRateNPerMm;
  if (unit == "N·m/deg") return limits::kMaxTorsionRateNmPerDeg;
  return kMaxAxleAim;
}

}  // namespace

std::string_view NameOf(AxleSweepKind kind) {
  switch (kind) {
    case AxleSweepKind::kBump:
      return "bump";
    case AxleSweepKind::kRoll:
      return "roll";
    case AxleSweepKind::kSteer:
      return "steer";
  }
  return "";
}

std::optional<AxleSweepKind> AxleSweepKindNamed(std::string_view name) {
  for (AxleSweepKind kind : kAxleSweepKinds) {
    if (NameOf(kind) == name) return kind;
  }
  return std::nullopt;
}

namespace {

// A finite decimal number filling all of `text` (std::from_chars: no hexadecimal, no locale).
std::optional<double> NumberIn(std::string_view text) {
  double value = 0.0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || status != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

AxleTarget ParseAxleTarget(std::string_view text) {
  const auto refuse = [&](const std::string& what) {
    throw InputError("target " + Quoted(text) + ": " + what +
                         " (expected SWEEP:COLUMN=AIM[/TOLERANCE], SWEEP bump, roll or steer, "
                         "AIM a number, design, initial or [NUMBER+]NUMBER*COLUMN)",
                     "target");
  };
  const std::size_t colon = text.find(':');
  const std::size_t equals = text.find('=');
  if (colon == std::string_view::npos || equals == std::string_view::npos || equals < colon) {
    refuse("no SWEEP:COLUMN=");
  }
  AxleTarget target;
  const std::optional<AxleSweepKind> sweep = AxleSweepKindNamed(text.substr(0, colon));
  if (!sweep) refuse("unknown sweep");
  target.sweep = *sweep;
  target.column = std::string(text.substr(colon + 1, equals - colon - 1));
  if (target.column.empty()) refuse("no column");
  std::string_view aim = text.substr(equals + 1);
  if (const std::size_t slash = aim.rfind('/'); slash != std::string_view::npos) {
    const std::optional<double> tolerance = NumberIn(aim.substr(slash + 1));
    if (!tolerance || !(*tolerance > 0.0)) refuse("the tolerance is not a positive number");
    target.tolerance = tolerance;
    aim = aim.substr(0, slash);
  }
  if (aim == "design") {
    target.kind = AxleTargetKind::kDesign;
  } else if (aim == "initial") {
    target.kind = AxleTargetKind::kInitial;
  } else if (const std::size_t star = aim.find('*'); star != std::string_view::npos) {
    // OFFSET+FACTOR or OFFSET-FACTOR before the '*': the last sign that is not a number's own
    // (a leading one, an exponent's).
    std::string_view factor_text = aim.substr(0, star);
    for (std::size_t i = factor_text.size(); i-- > 1;) {
      const char c = factor_text[i];
      const char before = factor_text[i - 1];
      if ((c == '+' || c == '-') && before != 'e' && before != 'E') {
        const std::optional<double> offset = NumberIn(factor_text.substr(0, i));
        if (!offset) refuse("the offset is not a finite number");
        target.offset = *offset;
        factor_text = factor_text.substr(c == '+' ? i + 1 : i);
        break;
      }
    }
    const std::optional<double> factor = NumberIn(factor_text);
    if (!factor) refuse("the factor is not a finite number");
    target.kind = AxleTargetKind::kProportional;
    target.value = *factor;
    target.of = std::string(aim.substr(star + 1));
    if (target.of.empty()) refuse("no column after '*'");
  } else if (const std::optional<double> value = NumberIn(aim)) {
    target.value = *value;
  } else {
    refuse("the aim is not a number, design, initial or [NUMBER+]NUMBER*COLUMN");
  }
  return target;
}

bool IsAxleInputOrRecord(std::string_view column) {
  return column == "travel_mm_left" || column == "travel_mm_right" || column == "rack_mm" ||
         column.starts_with("rack_mm_") || column.starts_with("iterations_") ||
         column.starts_with("max_residual_mm_");
}

MeasuredAxleCurves MeasuredCurvesOf(CsvTable table) {
  AxlePath path = AxleSweepOf(table, /*steers=*/true);
  return {.table = std::move(table), .path = std::move(path)};
}

std::vector<AxleTarget> MeasuredTargets(const MeasuredAxleCurves& curves, int measured) {
  std::vector<AxleTarget> targets;
  for (const std::string& name : curves.table.names) {
    if (IsAxleInputOrRecord(name)) continue;
    targets.push_back({.column = name, .kind = AxleTargetKind::kMeasured, .measured = measured});
  }
  return targets;
}

std::optional<double> AxleColumnTolerance(std::string_view unit) {
  static constexpr std::pair<std::string_view, double> kTolerances[] = {
      {"mm", 1.0},   {"deg", 0.1},      {"mm/mm", 0.01}, {"deg/mm", 0.001},
      {"N/mm", 1.0}, {"N·m/deg", 10.0}, {"%", 1.0}};
  for (const auto& [name, tolerance] : kTolerances) {
    if (name == unit) return tolerance;
  }
  return std::nullopt;
}

AxleDesignProblem::AxleDesignProblem(AxleDesign design, AxleDesignSpec spec)
    : design_(std::move(design)), spec_(std::move(spec)) {
  if (spec_.targets.empty()) throw InputError("an axle optimisation needs a target", "target");
  const double move = spec_.move_tolerance_mm;
  if (!(move == 0.0 || (move >= kMinAxleTolerance && move <= kMaxAxleFactor))) {
    throw InputError("the move tolerance must be 0 (off) or a number of mm in [" +
                         Shown(kMinAxleTolerance) + ", " + Shown(kMaxAxleFactor) + "]",
                     "move_tolerance");
  }
  const AxleMechanism axle = design_.Build();
  AddSweeps(axle);
  // The initial tables: every target's column must exist, and the initial design must sweep.
  const std::optional<std::vector<AxleTable>> tables = Tables(design_);
  if (!tables) {
    throw InputError("the initial axle does not reach every position of its target sweeps",
                     "sweep");
  }
  for (std::size_t t = 0; t < spec_.targets.size(); ++t) {
    AddTarget(t, (*tables)[target_sweep_[t]]);
  }
  AddCoordinates(axle);
  if (spec_.move_tolerance_mm > 0.0) residual_count_ += parameter_count();
  if (spec_.start.size() > 0 && spec_.start.size() != parameter_count()) {
    throw std::invalid_argument("AxleDesignProblem: the start has the wrong size");
  }
}

void AxleDesignProblem::AddSweeps(const AxleMechanism& axle) {
  for (AxleSweepKind kind : kAxleSweepKinds) {
    const bool read = std::any_of(spec_.targets.begin(), spec_.targets.end(), [&](const auto& t) {
      return t.kind != AxleTargetKind::kMeasured && t.sweep == kind;
    });
    if (!read) continue;
    if (kind == AxleSweepKind::kSteer && !axle.steers()) {
      throw InputError("a steer target needs an axle that steers (a steering block)", "target");
    }
    sweeps_.push_back(
        {.path = PathOf(kind, spec_.ranges), .input = std::string(InputColumn(kind))});
  }
  const std::size_t measured_from = sweeps_.size();
  for (const MeasuredAxleCurves& curves : spec_.measured) {
    if (const std::optional<std::size_t> row = FirstRackRow(curves.table); row && !axle.steers()) {
      throw InputError(NoRackMessage(curves.table, *row), "target");
    }
    const bool steer = std::all_of(
        curves.path.positions.begin(), curves.path.positions.end(),
        [](const AxleInput& p) { return p.travel_left_mm == 0.0 && p.travel_right_mm == 0.0; });
    sweeps_.push_back({.path = curves.path, .input = steer ? "rack_mm" : "travel_mm_left"});
  }
  for (const AxleTarget& target : spec_.targets) {
    if (target.kind != AxleTargetKind::kMeasured) {
      target_sweep_.push_back(static_cast<std::size_t>(
          std::find_if(sweeps_.begin(), sweeps_.begin() + measured_from,
                       [&](const Sweep& s) { return s.path.kind == NameOf(target.sweep); }) -
          sweeps_.begin()));
      continue;
    }
    if (target.measured < 0 || target.measured >= static_cast<int>(spec_.measured.size())) {
      throw std::invalid_argument("AxleDesignProblem: a measured target without its table");
    }
    target_sweep_.push_back(measured_from + static_cast<std::size_t>(target.measured));
  }
}

void AxleDesignProblem::AddTarget(std::size_t t, const AxleTable& table) {
  const AxleTarget& target = spec_.targets[t];
  const bool measured = target.kind == AxleTargetKind::kMeasured;
  const std::string name =
      measured ? spec_.measured[target.measured].table.path + ": " + Quoted(target.column)
               : Quoted(Describe(target));
  const AxleColumn* column = FindColumn(table, target.column);
  if (column == nullptr) throw InputError(name + ": the axle's table has no such column", "target");
  const std::optional<double> tolerance = AxleColumnTolerance(column->unit);
  if (!tolerance || IsAxleInputOrRecord(target.column)) {
    throw InputError(name + ": not a quantity to aim at (" +
                         (tolerance ? std::string("an input of the sweep or the solver's record")
                                    : "unit '" + column->unit + "'") +
                         ")",
                     "target");
  }
  const double limit = AxleAimLimit(column->unit);
  const auto plausible = [&](double v, double most) {
    return std::isfinite(v) && std::abs(v) <= most;
  };
  if (measured) {
    const CsvTable& file = spec_.measured[target.measured].table;
    const std::vector<double>& values = *file.Find(target.column);
    for (std::size_t row = 0; row < values.size(); ++row) {
      if (!plausible(values[row], limit)) {
        throw InputError(file.path + ":" + std::to_string(file.lines[row]) + ": " +
                             Quoted(target.column) + ": not a finite number within ±" +
                             Shown(limit) + " " + column->unit + " (" + Shown(values[row]) + ")",
                         "target");
      }
    }
  }
  if (target.kind == AxleTargetKind::kProportional && FindColumn(table, target.of) == nullptr) {
    throw InputError(name + ": the axle's table has no column " + Quoted(target.of), "target");
  }
  const double in_force = target.tolerance.value_or(*tolerance);
  const auto refuse = [&](const std::string& what, double value, double most) {
    throw InputError(name + ": " + what + " " + Shown(value) + " is outside " +
                         (what == "the tolerance" ? "[" + Shown(kMinAxleTolerance) + ", "
                                                  : "[-" + Shown(most) + ", ") +
                         Shown(most) + "]" + (what == "the factor" ? "" : " " + column->unit),
                     "target");
  };
  if (!(in_force >= kMinAxleTolerance && in_force <= limit))
    refuse("the tolerance", in_force, limit);
  if (!plausible(target.value,
                 target.kind == AxleTargetKind::kProportional ? kMaxAxleFactor : limit)) {
    refuse(target.kind == AxleTargetKind::kProportional ? "the factor" : "the aim", target.value,
           target.kind == AxleTargetKind::kProportional ? kMaxAxleFactor : limit);
  }
  if (!plausible(target.offset, limit)) refuse("the offset", target.offset, limit);
  if (!(target.weight > 0.0 && target.weight <= kMaxAxleFactor)) {
    throw InputError(name + ": the weight must be a number in (0, " + Shown(kMaxAxleFactor) + "]",
                     "target");
  }
  tolerances_.push_back(in_force);
  initial_curves_.push_back(column->values);
  residual_count_ += static_cast<int>(column->values.size());
}

void AxleDesignProblem::AddCoordinates(const AxleMechanism& axle) {
  // Every free coordinate of every point, in ForEachAxlePoint's order.
  const Mechanism& left = axle.corner(Side::kLeft);
  const std::optional<Mechanism> right =
      design_.right ? std::optional<Mechanism>(axle.corner(Side::kRight)) : std::nullopt;
  AxleDesign scratch = design_;
  ForEachAxlePoint(scratch, spec_.groups, [&](const AxlePointRef& ref, Vec3& point) {
    Box box{.min = point - Vec3::Constant(spec_.half_width_mm),
            .max = point + Vec3::Constant(spec_.half_width_mm)};
    if (ref.group == AxlePointGroup::kJoints) {
      const Mechanism& corner = ref.side == Side::kLeft ? left : *right;
      for (const ChassisJointInfo& joint : corner.chassis_joints()) {
        if (joint.id == ref.name && joint.envelope.IsBounded()) box = joint.envelope;
      }
    }
    for (int k = 0; k < 3; ++k) {
      if (!ref.free[k]) continue;
      coordinates_.push_back({.ref = ref,
                              .axis = k,
                              .start = point(k),
                              .lower = std::min(box.min(k), point(k)),
                              .upper = std::max(box.max(k), point(k))});
    }
  });
  if (coordinates_.empty()) {
    throw InputError("the axle has no point of the groups to vary", "vary");
  }
}

std::vector<std::size_t> AxleDesignProblem::UnmovedTargets(const Eigen::MatrixXd& jacobian) const {
  if (jacobian.rows() != residual_count() || jacobian.cols() != parameter_count()) {
    throw std::invalid_argument("AxleDesignProblem::UnmovedTargets: a Jacobian of another size");
  }
  const Eigen::VectorXd span = upper_bounds() - lower_bounds();
  std::vector<std::size_t> unmoved;
  Eigen::Index row = 0;
  for (std::size_t t = 0; t < spec_.targets.size(); ++t) {
    const auto rows = static_cast<Eigen::Index>(this->rows(t));
    // The most any one coordinate can move the target's residuals over its whole box, to first
    // order, in tolerances.
    const double reach = (jacobian.middleRows(row, rows).cwiseAbs() * span.asDiagonal()).maxCoeff();
    const bool chosen = spec_.targets[t].kind != AxleTargetKind::kMeasured;
    if (chosen && !(reach >= kMinTargetReach)) unmoved.push_back(t);
    row += rows;
  }
  return unmoved;
}

std::string AxleDesignProblem::target_name(std::size_t t) const {
  const AxleTarget& target = spec_.targets.at(t);
  if (target.kind != AxleTargetKind::kMeasured) return Describe(target);
  return std::filesystem::path(spec_.measured[target.measured].table.path).filename().string() +
         ":" + target.column;
}

std::string AxleDesignProblem::name() const { return "axle:" + design_.left.name; }

Eigen::VectorXd AxleDesignProblem::start() const {
  if (spec_.start.size() > 0) return spec_.start;
  Eigen::VectorXd x(parameter_count());
  for (int i = 0; i < parameter_count(); ++i) x[i] = coordinates_[i].start;
  return x;
}

Eigen::VectorXd AxleDesignProblem::lower_bounds() const {
  Eigen::VectorXd x(parameter_count());
  for (int i = 0; i < parameter_count(); ++i) x[i] = coordinates_[i].lower;
  return x;
}

Eigen::VectorXd AxleDesignProblem::upper_bounds() const {
  Eigen::VectorXd x(parameter_count());
  for (int i = 0; i < parameter_count(); ++i) x[i] = coordinates_[i].upper;
  return x;
}

AxleDesign AxleDesignProblem::DesignAt(const Eigen::VectorXd& x) const {
  if (x.size() != parameter_count()) {
    throw std::invalid_argument("AxleDesignProblem: x has the wrong size");
  }
  AxleDesign design = design_;
  int i = 0;
  ForEachAxlePoint(design, spec_.groups, [&](const AxlePointRef& ref, Vec3& point) {
    for (int k = 0; k < 3; ++k) {
      if (ref.free[k]) point(k) = x[i++];
    }
  });
  Reconcile(design);
  return design;
}

std::optional<std::vector<AxleTable>> AxleDesignProblem::Tables(const AxleDesign& design) const {
  std::optional<AxleMechanism> axle;
  try {
    axle.emplace(design.Build());
  } catch (const InputError&) {
    return std::nullopt;
  }
  std::vector<AxleTable> tables;
  for (const Sweep& sweep : sweeps_) {
    AxleSweepData data(sweep.path, /*with_velocities=*/true);
    RunAxleSweep(*axle, spec_.newton, data);
    if (!data.complete() || data.solved_count() != data.path.size()) return std::nullopt;
    tables.push_back(ComputeAxleTable(*axle, data));
  }
  return tables;
}

std::optional<std::vector<AxleTargetCurve>> AxleDesignProblem::CurvesOf(
    const std::vector<AxleTable>& tables) const {
  std::vector<AxleTargetCurve> curves;
  for (std::size_t t = 0; t < spec_.targets.size(); ++t) {
    const AxleTarget& target = spec_.targets[t];
    const Sweep& sweep = sweeps_[target_sweep_[t]];
    const AxleTable& table = tables[target_sweep_[t]];
    AxleTargetCurve curve{.input = table.column(sweep.input).values,
                          .achieved = table.column(target.column).values};
    const std::size_t design_row = sweep.path.design_index;
    switch (target.kind) {
      case AxleTargetKind::kValue:
        curve.target.assign(curve.achieved.size(), target.value);
        break;
      case AxleTargetKind::kDesign:
        curve.target.assign(curve.achieved.size(), curve.achieved.at(design_row));
        break;
      case AxleTargetKind::kInitial:
        curve.target = initial_curves_[t];
        break;
      case AxleTargetKind::kProportional:
        curve.target = table.column(target.of).values;
        for (double& v : curve.target) v = target.offset + target.value * v;
        break;
      case AxleTargetKind::kMeasured:
        curve.target = *spec_.measured[target.measured].table.Find(target.column);
        break;
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::optional<std::vector<AxleTargetCurve>> AxleDesignProblem::Curves(
    const Eigen::VectorXd& x) const {
  const std::optional<std::vector<AxleTable>> tables = Tables(DesignAt(x));
  if (!tables) return std::nullopt;
  return CurvesOf(*tables);
}

std::vector<AxleTargetDeviation> AxleDesignProblem::Deviations(
    const std::vector<AxleTargetCurve>& curves) const {
  std::vector<AxleTargetDeviation> deviations;
  for (std::size_t t = 0; t < curves.size(); ++t) {
    const AxleTargetCurve& curve = curves[t];
    AxleTargetDeviation d;
    double sum = 0.0;
    for (std::size_t i = 0; i < curve.achieved.size(); ++i) {
      const double e = curve.achieved[i] - curve.target[i];
      sum += (e / tolerances_[t]) * (e / tolerances_[t]);
      d.max_abs = std::max(d.max_abs, std::abs(e));
    }
    d.rms = std::sqrt(sum / static_cast<double>(std::max<std::size_t>(curve.achieved.size(), 1)));
    deviations.push_back(d);
  }
  return deviations;
}

bool AxleDesignProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  if (jacobian != nullptr) {
    throw std::logic_error(
        "AxleDesignProblem has no derivatives: wrap it in a "
        "CentralDifferenceProblem");
  }
  const std::optional<std::vector<AxleTargetCurve>> curves =
      Curves(Eigen::Map<const Eigen::VectorXd>(x, parameter_count()));
  if (!curves) return false;
  int r = 0;
  for (std::size_t t = 0; t < curves->size(); ++t) {
    const AxleTargetCurve& curve = (*curves)[t];
    const double scale = std::sqrt(spec_.targets[t].weight) / tolerances_[t];
    for (std::size_t i = 0; i < curve.achieved.size(); ++i) {
      residuals[r++] = (curve.achieved[i] - curve.target[i]) * scale;
    }
  }
  if (spec_.move_tolerance_mm > 0.0) {
    for (int i = 0; i < parameter_count(); ++i) {
      residuals[r++] = (x[i] - coordinates_[i].start) / spec_.move_tolerance_mm;
    }
  }
  return r == residual_count_;
}

}  // namespace suspopt
