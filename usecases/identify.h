// Identification as a library call (docs/optimisation.md "Identification from measured curves"):
// the chassis joints of a mechanism fitted to measured curves, and how well the curves determine
// each of them. The fit is the whole-mechanism optimisation towards the curves, every criterion
// the file holds a target and nothing held at the initial design's curves; the estimate adds the
// Gauss–Newton covariance of the fitted joints. What `suspopt identify` runs.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/mechanism.h"
#include "core/opt/parameter_covariance.h"
#include "problems/design_targets.h"
#include "usecases/optimize.h"

namespace suspopt {

struct IdentifySpec {
  std::string curves_csv;      // the measured curves, with `analyze --out` columns
  std::string mechanism_path;  // for messages
  std::vector<std::string> solvers = {"ceres"};  // whole-mechanism solvers, each from every start
  RobustLoss loss = {};
  int max_iterations = 1000;
  int random_starts = 0;
  std::uint64_t seed = 1;
  std::vector<CriterionTarget> reference = {};  // the true curves of a study; empty: none
  std::function<void(std::size_t, std::size_t, const std::string&, const std::string&)> on_solve =
      {};
  std::function<void(const OptimizeRun&)> on_run = {};
  bool isolate_ipopt = false;  // OptimizeSpec::isolate_ipopt

  // The fit as the optimisation it is: the curves as targets, none held, no per-joint start, the
  // joint-distance constraint off (measured joints are where they are).
  OptimizeSpec AsOptimizeSpec() const;
};

// What the fit says about one coordinate of a chassis joint.
enum class EstimateStatus {
  kDetermined,    // a parameter with a finite standard error
  kUndetermined,  // a parameter along a direction the curves do not see
  kOnEnvelope,    // a parameter stopped by its envelope: its standard error assumes it free
  kHeld,          // not a parameter: the joint of an R pair slides along its axis without effect
};
std::string_view ToString(EstimateStatus status);

struct JointEstimate {
  std::string id;                // "link.joint"
  Vec3 position = Vec3::Zero();  // mm
  // mm: infinity where undetermined, 0 where held.
  Vec3 standard_error = Vec3::Zero();
  std::array<EstimateStatus, 3> status = {};
};

struct IdentifyResult {
  OptimizeResult fit;
  // Of the fitted design (absent without one, or where the problem cannot be evaluated there).
  std::optional<ParameterCovariance> covariance = {};
  std::vector<JointEstimate> joints = {};  // in chassis_joints() order; empty without a design
  // The weakest direction's components of at least 0.1, largest first: ("toe_link.inner.y", 0.7).
  std::vector<std::pair<std::string, double>> weakest_direction = {};
  int residual_count = 0;
  int parameter_count = 0;
};

// Throws InputError for curves that do not fit the mechanism (TargetsFromCurves: `FILE:LINE:
// COLUMN: what`), a mechanism the optimisation refuses and an unknown solver; a
// solver that fails is a run without a design (fit.status kNoDesign).
IdentifyResult Identify(const Mechanism& mechanism, const IdentifySpec& spec);

// The optimisation's report (ToJson of the fit) with an "identification" object: the residual
// standard deviation, rank, condition number, the weakest direction and every joint's estimate
// (docs/optimisation.md "The identification report").
nlohmann::json ToJson(const IdentifyResult& result, const IdentifySpec& spec);

// What `suspopt identify` prints: the fit, each curve's residual RMS and largest residual in its
// unit, every joint coordinate with its standard error, and the determination.
std::string IdentifyTable(const IdentifyResult& result, const IdentifySpec& spec);

// Why `result` is not a success, in one line naming the mechanism file; empty on success.
std::string FailureLine(const IdentifyResult& result, const IdentifySpec& spec);

}  // namespace suspopt
