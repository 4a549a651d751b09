// suspopt.optimize_axle (docs/python.md "Use cases"): an axle's optimisation, or with measured
// tables its identification, with keyword options that mirror `suspopt optimize AXLE --target`
// and `suspopt identify AXLE --curves`, and a result whose `to_json()` and `table()` write what
// the commands' report and table do.
#include "python/axle_bindings.h"

#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "usecases/optimize_axle.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace suspopt::python {
namespace {

using Range = std::tuple<double, double, double>;

struct AxleOutcome {
  AxleOptimizeResult result;
};

AxleOutcome RunOptimizeAxle(const std::string& path, const std::vector<std::string>& targets,
                            const std::vector<std::string>& curves,
                            const std::vector<std::string>& vary, const std::string& sides,
                            double half_width_mm, double move_tolerance_mm,
                            const std::optional<Range>& bump, const std::optional<Range>& roll,
                            const std::optional<Range>& steer,
                            const std::vector<std::string>& solvers, int max_iterations) {
  if (sides != "mirrored" && sides != "free") {
    throw InputError("sides must be 'mirrored' or 'free', not '" + sides + "'");
  }
  if (!(half_width_mm >= 0.0 && half_width_mm <= 500.0)) {
    throw InputError("half_width_mm must be in [0, 500]");
  }
  if (max_iterations < 1 || max_iterations > limits::kMaxFitIterations) {
    throw InputError("max_iterations must be in [1, " + std::to_string(limits::kMaxFitIterations) +
                     "]");
  }
  CheckItems(solvers, "solvers", /*required=*/true);
  CheckItems(targets, "targets", /*required=*/false);
  CheckItems(curves, "curves", /*required=*/false);
  CheckItems(vary, "vary", /*required=*/false);
  CheckedPath(path);
  CheckedPaths(curves);
  if (targets.empty() && curves.empty()) {
    throw InputError("give targets= or curves=: an axle's optimisation needs a target");
  }
  AxleOptimizeSpec spec{.solvers = solvers,
                        .max_iterations = max_iterations,
                        .free_sides = sides == "free",
                        .estimate = !curves.empty()};
  for (const std::string& t : targets) spec.design.targets.push_back(ParseAxleTarget(t));
  for (const std::string& file : curves) {
    spec.design.measured.push_back(MeasuredCurvesOf(ReadCsvTable(file)));
    const int index = static_cast<int>(spec.design.measured.size()) - 1;
    for (AxleTarget& t : MeasuredTargets(spec.design.measured.back(), index)) {
      spec.design.targets.push_back(std::move(t));
    }
  }
  if (!vary.empty() || !curves.empty()) {
    spec.design.groups.clear();
    for (const std::string& name : vary) {
      const std::optional<AxlePointGroup> group = AxlePointGroupNamed(name);
      if (!group) {
        throw InputError("unknown group '" + name + "' (expected joints, rockers, dampers, bars)");
      }
      spec.design.groups.push_back(*group);
    }
    if (spec.design.groups.empty()) spec.design.groups = {AxlePointGroup::kJoints};
  }
  spec.design.half_width_mm = half_width_mm;
  spec.design.move_tolerance_mm = move_tolerance_mm;
  const auto range = [](const Range& r) {
    return TravelRange{.from = std::get<0>(r), .to = std::get<1>(r), .step = std::get<2>(r)};
  };
  if (bump) spec.design.ranges.bump = range(*bump);
  if (roll) spec.design.ranges.roll = range(*roll);
  if (steer) spec.design.ranges.steer = range(*steer);
  return Interruptible(
      [&] { return AxleOutcome{.result = OptimizeAxle(LoadAxleDesign(path), spec)}; });
}

}  // namespace

void AddAxleBindings(py::module_& m) {
  py::class_<AxleOutcome>(m, "AxleOptimizeResult",
                          "What suspopt.optimize_axle returns: the best design, each target's "
                          "deviation, every solve's record.")
      .def_property_readonly(
          "status", [](const AxleOutcome& o) { return std::string(ToString(o.result.status)); },
          "'converged', 'not converged' or 'no design'.")
      .def_property_readonly(
          "converged",
          [](const AxleOutcome& o) { return o.result.status == AxleOptimizeStatus::kConverged; })
      .def_property_readonly(
          "axle",
          [](const AxleOutcome& o) -> std::shared_ptr<AxleMechanism> {
            if (!o.result.result) return nullptr;
            return std::make_shared<AxleMechanism>(o.result.result->Build());
          },
          "The optimised axle (an Axle), or None when no solver returned one.")
      .def_property_readonly(
          "deviation", [](const AxleOutcome& o) { return o.result.result_rms; },
          "The RMS of every residual at the result, in tolerances.")
      .def_property_readonly("initial_deviation",
                             [](const AxleOutcome& o) { return o.result.initial_rms; })
      .def_property_readonly(
          "failure",
          [](const AxleOutcome& o) {
            return AxleFailureLine(o.result, o.result.problem->initial().left.name);
          },
          "Why the result is not a success, in one line; '' when converged.")
      .def(
          "write",
          [](const AxleOutcome& o, const std::string& path) {
            if (!o.result.result) throw InputError("no design to write");
            AxleDesign written = *o.result.result;
            const std::string comment = "by suspopt.optimize_axle";
            OutputBatch batch;
            if (written.right) {
              const std::string right = TaggedPath(CheckedPath(path), "right");
              written.left.axle->right_file = std::filesystem::path(right).filename().string();
              batch.Write(right, MechanismFileText(*written.right, comment));
            }
            batch.Write(CheckedPath(path), MechanismFileText(written.left, comment));
            batch.Commit();
          },
          "path"_a, "Writes the optimised axle (and, with a right corner, PATH's .right.yaml).")
      .def(
          "to_json", [](const AxleOutcome& o) { return ToJson(o.result).dump(2); },
          "The JSON report of `suspopt optimize AXLE --target ... --report`.")
      .def(
          "table", [](const AxleOutcome& o) { return AxleOptimizeTable(o.result); },
          "The table `suspopt optimize AXLE --target ...` prints.");

  m.def(
      "optimize_axle", &RunOptimizeAxle, "path"_a, py::kw_only(),
      "targets"_a = std::vector<std::string>{}, "curves"_a = std::vector<std::string>{},
      "vary"_a = std::vector<std::string>{}, "sides"_a = "mirrored", "half_width_mm"_a = 20.0,
      "move_tolerance_mm"_a = 0.0, "bump"_a = py::none(), "roll"_a = py::none(),
      "steer"_a = py::none(), "solvers"_a = std::vector<std::string>{"ceres"},
      "max_iterations"_a = 200,
      R"(Optimises an axle's points towards targets on its columns, as `suspopt optimize AXLE --target`.

targets: 'SWEEP:COLUMN=AIM[/TOLERANCE]' items (docs/axles.md "Optimising an axle").
curves: measured axle tables to fit instead (or as well), as `suspopt identify AXLE --curves`;
    the result then holds each coordinate's standard error in to_json().
vary: groups of points that move (joints, rockers, dampers, bars; default all, with curves the
    joints); sides: 'mirrored' or 'free'; half_width_mm: the envelope of a point without the
    file's; move_tolerance_mm: each coordinate's move as a residual of that tolerance (0: off).
bump, roll, steer: (from, to, step) mm of each sweep.
Raises InputError for a malformed target, a column the axle's table does not hold, or a file
that is not a valid axle; a solver that fails is a result without a design.)");
}

}  // namespace suspopt::python
