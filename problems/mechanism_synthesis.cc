#include "problems/mechanism_synthesis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <variant>

#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"
#include "problems/joint_fit_problem.h"
#include "problems/line_fit_problem.h"

namespace suspopt {
namespace {

// The criteria of a synthesis: the paper's four and the imposed steering criterion, if any.
std::vector<Criterion> CriteriaOf(const ScaleCoefficients& scale) {
  std::vector<Criterion> criteria = PaperCriteria();
  if (!scale.steering.empty()) criteria.push_back(*FindCriterion(scale.steering));
  return criteria;
}

// The channels the criteria read.
std::vector<Channel> CriteriaChannels(const std::vector<Criterion>& criteria) {
  std::vector<Channel> channels;
  for (const Criterion& criterion : criteria) channels.push_back(*FindChannel(criterion.channel));
  return channels;
}

ScaleCoefficients ScaleOf(const Mechanism& mechanism, const SynthesisOptions& options) {
  if (options.scale) return *options.scale;
  const auto& synthesis = mechanism.description().synthesis;
  if (!synthesis) {
    throw InputError(mechanism.name() +
                     ": no synthesis block: the scale coefficients (synthesis.scale) are needed");
  }
  return ScaleCoefficientsOf(*synthesis, mechanism.name(), /*refuse_others=*/true);
}

// Compares the achieved curve with the imposed one where both exist (the achieved analysis may
// have stopped early); `offset` is the index of the achieved curve's first travel in the imposed.
CriterionOutcome Compare(const Criterion& criterion, const std::vector<double>& initial,
                         const std::vector<double>& imposed, const std::vector<double>& achieved,
                         std::size_t offset) {
  CriterionOutcome c;
  c.name = std::string(criterion.name);
  c.unit = std::string(criterion.unit);
  c.initial_max = MaxAbsVariation(initial);
  c.imposed_max = MaxAbsVariation(imposed);
  c.achieved_max = MaxAbsVariation(achieved);
  double sum = 0.0;
  for (std::size_t i = 0; i < achieved.size(); ++i) {
    const double deviation = achieved[i] - imposed[offset + i];
    sum += deviation * deviation;
    c.max_deviation = std::max(c.max_deviation, std::abs(deviation));
  }
  c.rms_deviation = achieved.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(achieved.size()));
  return c;
}

// A chassis joint's fit follows from the kind of the equations that bind it: constant distances
// make the paper's sphere fit, a point on a carrier-fixed line the line fit, and a kind of a
// program's own has none here. The visitor is exhaustive, so a new built-in constraint kind does
// not compile until it says its fit.
enum class JointFit { kSpheres, kAxisLine, kNone };
struct FitOfKind {
  JointFit operator()(const DistanceConstraint&) const { return JointFit::kSpheres; }
  JointFit operator()(const PointOnLineConstraint&) const { return JointFit::kAxisLine; }
  JointFit operator()(const UserConstraint&) const { return JointFit::kNone; }
};

JointFit FitOf(const Mechanism& mechanism, int joint) {
  for (const PositionConstraint& c : mechanism.constraints()) {
    if (c.chassis_joint == joint) return std::visit(FitOfKind{}, c.kind);
  }
  return JointFit::kNone;
}

// Throws InputError naming the first joint the synthesis cannot fit.
void RequireFits(const Mechanism& mechanism) {
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    if (FitOf(mechanism, static_cast<int>(j)) != JointFit::kNone) continue;
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const Link& link = mechanism.links()[static_cast<std::size_t>(info.link)];
    throw InputError(mechanism.name() + ": the per-joint synthesis has no fit for joint '" +
                     info.id + "' of " + std::string(link.type()) + " link '" + link.name +
                     "' (its equations are of a kind defined outside the library); optimise the "
                     "whole mechanism instead");
  }
}

}  // namespace

ScaleCoefficients WithPaperScales(const Mechanism& mechanism, const std::array<double, 4>& paper) {
  ScaleCoefficients scale;
  if (const auto& file = mechanism.description().synthesis) {
    scale = ScaleCoefficientsOf(*file, mechanism.name(), /*refuse_others=*/false);
  }
  scale.track = paper[0];
  scale.wheelbase = paper[1];
  scale.camber = paper[2];
  scale.toe = paper[3];
  return scale;
}

namespace {

// Step 1 of the paper: the initial mechanism swept over its travel, with its kinematic curves.
SweepData AnalyseInitial(const Mechanism& mechanism, const SynthesisOptions& options,
                         SynthesisResult* result) {
  SweepData initial(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, options.newton, initial);
  if (!initial.complete()) {
    throw InputError(
        mechanism.name() +
        ": the initial mechanism cannot be analysed over its travel: " + initial.Describe());
  }
  result->initial = ComputeKinematicCurves(mechanism, initial);
  return initial;
}

// Steps 2–4: the reduced variations imposed, the carrier's poses along them and every carrier
// point's trajectory (one column per position).
std::vector<Eigen::Matrix3Xd> CarrierTrajectories(const Mechanism& mechanism,
                                                  const SweepData& initial,
                                                  SynthesisResult* result) {
  result->imposed = ImposeTrajectory(mechanism, initial, result->initial, result->scale);
  std::vector<Eigen::Matrix3Xd> trajectories;
  for (std::size_t p = 0; p < mechanism.carrier_points().size(); ++p) {
    trajectories.push_back(
        CarrierPointTrajectory(mechanism, result->imposed.poses, static_cast<int>(p)));
  }
  return trajectories;
}

// What step 5 fits one joint with: its start (the offset, inside a bounded envelope when the
// solver enforces it) and whether the envelope is enforced.
struct JointFitStart {
  Vec3 base;
  bool enforce = false;
};

// Step 5 for a joint whose constraint is a point on a line (a strut's slider): the joint that
// puts the imposed poses' axis lines through it.
FitOutcome FitAxisLine(const Mechanism& mechanism, const ChassisJointInfo& info,
                       const ImposedTrajectory& imposed, const JointFitStart& start,
                       const Solver& solver, const SynthesisOptions& options, Vec3* joint) {
  FitOutcome fit;
  fit.joint = info.id;
  // The axis lines of the imposed poses, fixed in the carrier as in the initial design.
  LineFitSpec spec;
  spec.joint_id = info.id;
  const auto index = &info - mechanism.chassis_joints().data();
  for (const PositionConstraint& c : mechanism.constraints()) {
    const auto* on_line = std::get_if<PointOnLineConstraint>(&c.kind);
    if (c.chassis_joint != index || on_line == nullptr) continue;
    std::vector<Vec3>& normals = on_line->normal == 0 ? spec.normals1 : spec.normals2;
    for (const CarrierPose& pose : imposed.poses) {
      normals.push_back(PointFromTriad(pose, on_line->normal_triad) - pose.gs);
    }
    if (spec.points.empty()) {
      for (const CarrierPose& pose : imposed.poses) {
        spec.points.push_back(PointFromTriad(pose, c.triad));
      }
    }
  }
  spec.base_joint = start.base;
  spec.envelope = info.envelope;
  spec.enforce_envelope = start.enforce;
  const LineFitProblem problem(std::move(spec));
  fit.singular_values = problem.singular_values();
  fit.summary = solver.Solve(problem, options.limits);
  if (fit.summary.parameters.size() == 3) {
    *joint = problem.Joint(fit.summary.parameters.data());
    Eigen::VectorXd r(problem.residual_count());
    if (problem.Residuals(fit.summary.parameters.data(), r.data(), nullptr)) {
      fit.rms_residual_mm = std::sqrt(r.squaredNorm() / static_cast<double>(r.size() / 2));
    }
  }
  return fit;
}

// Step 5 for a spherical or revolute joint: the least-squares fit of the paper, the joint that
// keeps its link's carrier points at constant distances along their trajectories.
FitOutcome FitSphere(const Mechanism& mechanism, const ChassisJointInfo& info,
                     const std::vector<Eigen::Matrix3Xd>& trajectories, const JointFitStart& start,
                     const Solver& solver, const SynthesisOptions& options, Vec3* joint) {
  const Link& link = mechanism.links()[static_cast<std::size_t>(info.link)];
  FitOutcome fit;
  fit.joint = info.id;
  JointFitSpec spec;
  spec.joint_id = info.id;
  for (const std::string& point : link.carrier) {
    spec.carrier_points.push_back(point);
    spec.trajectories.push_back(
        trajectories[static_cast<std::size_t>(mechanism.FindCarrierPoint(point))]);
  }
  spec.base_joint = start.base;
  spec.envelope = info.envelope;
  spec.enforce_envelope = start.enforce;
  spec.revolute = link.chassis.size() == 2;
  spec.guarded = options.guarded;
  spec.rcond = options.rcond;
  spec.max_move_mm = options.max_move_mm;
  const JointFitProblem problem(std::move(spec));
  fit.singular_values = problem.singular_values();
  fit.frozen_directions = static_cast<int>(problem.frozen_basis().cols());
  for (Eigen::Index d = 0; d < problem.frozen_basis().cols(); ++d) {
    fit.frozen.push_back(problem.frozen_basis().col(d));
  }
  fit.revolute_axis = problem.revolute_axis();
  fit.summary = solver.Solve(problem, options.limits);
  if (fit.summary.parameters.size() == problem.parameter_count()) {
    *joint = problem.Joint(fit.summary.parameters.data());
    const Eigen::VectorXd u = fit.summary.parameters.head(problem.free_dimensions());
    const double bound = (1.0 - 1e-6) * problem.max_move_mm();
    fit.at_move_limit = u.size() > 0 && (u.cwiseAbs().maxCoeff() >= bound || u.norm() >= bound);
    Eigen::VectorXd r(problem.residual_count());
    if (problem.Residuals(fit.summary.parameters.data(), r.data(), nullptr)) {
      fit.rms_residual_mm = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    }
  }
  return fit;
}

// Step 5: one fit per chassis joint, in order; the joints found (the design's where a fit
// returned none).
std::vector<Vec3> FitJoints(const Mechanism& mechanism,
                            const std::vector<Eigen::Matrix3Xd>& trajectories, const Solver& solver,
                            const SynthesisOptions& options, SynthesisResult* result) {
  const Vec3 offset = options.start_offset_mm * Vec3(1.0, -1.0, 1.0).normalized();
  std::vector<Vec3> joints;
  for (const ChassisJointInfo& info : mechanism.chassis_joints()) {
    JointFitStart start{.base = info.position + offset,
                        .enforce = solver.handles_constraints() && info.envelope.IsBounded()};
    if (start.enforce) {
      // The start must be feasible for an interior-point method: clamp the offset start.
      start.base = start.base.cwiseMax(info.envelope.min).cwiseMin(info.envelope.max);
    }
    Vec3 joint = info.position;
    const auto index = static_cast<int>(&info - mechanism.chassis_joints().data());
    FitOutcome fit =
        FitOf(mechanism, index) == JointFit::kAxisLine
            ? FitAxisLine(mechanism, info, result->imposed, start, solver, options, &joint)
            : FitSphere(mechanism, info, trajectories, start, solver, options, &joint);
    if (!fit.summary.converged() && result->ok()) {
      result->status = "fit_failed";
      result->message = fit.summary.BriefReport();
    }
    JointOutcome outcome;
    outcome.id = info.id;
    outcome.initial = info.position;
    outcome.result = joint;
    outcome.moved_mm = (joint - info.position).norm();
    outcome.envelope_violation_mm = info.envelope.Violation(joint);
    outcome.inside_envelope = outcome.envelope_violation_mm <= Box::kTolerance;
    outcome.envelope_enforced = start.enforce;
    result->joints.push_back(outcome);
    result->fits.push_back(std::move(fit));
    joints.push_back(joint);
  }
  return joints;
}

// Step 6: the synthesized mechanism analysed, its criteria's table (empty columns unless it can
// be analysed; then the status says why) and in *first_row the sweep's first solved position.
ChannelTable AnalyseSynthesized(const std::vector<Criterion>& criteria,
                                const SynthesisOptions& options, SynthesisResult* result,
                                std::size_t* first_row) {
  ChannelTable table;
  table.channels = CriteriaChannels(criteria);
  table.columns.resize(criteria.size());
  *first_row = 0;
  try {
    const Mechanism synthesized(result->synthesized);
    SweepData achieved(TravelGrid::FromRange(synthesized.description().travel));
    RunSweep(synthesized, options.newton, achieved);
    if (achieved.design_solved) {
      result->achieved = ComputeKinematicCurves(synthesized, achieved);
      table = ComputeChannelTable(synthesized, achieved, CriteriaChannels(criteria));
      *first_row = achieved.first_solved;
    }
    if (!achieved.complete() && result->ok()) {
      result->status = "achieved_incomplete";
      result->message = "the synthesized mechanism: " + achieved.Describe();
    }
  } catch (const InputError& e) {
    if (result->ok()) {
      result->status = "invalid_result";
      result->message = std::string("the synthesized mechanism is not valid: ") + e.what();
    }
  }
  return table;
}

}  // namespace

SynthesisResult Synthesize(const Mechanism& mechanism, const Solver& solver,
                           const SynthesisOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  SynthesisResult result;
  result.mechanism = mechanism.name();
  result.mechanism_file = MechanismFileText(mechanism.description());
  result.solver = solver.name();
  result.solver_options = solver.options();
  result.scale = ScaleOf(mechanism, options);
  result.guarded = options.guarded;
  RequireFits(mechanism);
  const SweepData initial = AnalyseInitial(mechanism, options, &result);
  const std::vector<Criterion> criteria = CriteriaOf(result.scale);
  const ChannelTable initial_table =
      ComputeChannelTable(mechanism, initial, CriteriaChannels(criteria));
  const std::vector<Eigen::Matrix3Xd> trajectories =
      CarrierTrajectories(mechanism, initial, &result);
  result.synthesized =
      WithChassisJoints(mechanism, FitJoints(mechanism, trajectories, solver, options, &result));
  std::size_t first_row = 0;
  const ChannelTable achieved_table = AnalyseSynthesized(criteria, options, &result, &first_row);
  // The same travel grid: the design row of each table is the design index less its first row.
  const std::size_t design = initial.grid.design_index;
  for (const Criterion& criterion : criteria) {
    result.criteria.push_back(
        Compare(criterion, CriterionCurve(criterion, initial_table, design - initial.first_solved),
                result.imposed.Target(criterion.name),
                CriterionCurve(criterion, achieved_table, design - first_row), first_row));
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

nlohmann::json ToJson(const SynthesisResult& r) {
  const auto point = [](const Vec3& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); };
  nlohmann::json criteria = nlohmann::json::object();
  for (const CriterionOutcome& c : r.criteria) {
    criteria[c.name] = {
        {"unit", c.unit},
        {"initial_max", c.initial_max},
        {"imposed_max", c.imposed_max},
        {"achieved_max", c.achieved_max},
        {"rms_deviation", c.rms_deviation},
        {"max_deviation", c.max_deviation},
        {"reduction", c.initial_max > 0.0 ? 1.0 - c.achieved_max / c.initial_max : 0.0}};
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const JointOutcome& j : r.joints) {
    joints.push_back({{"id", j.id},
                      {"initial", point(j.initial)},
                      {"result", point(j.result)},
                      {"moved_mm", j.moved_mm},
                      {"inside_envelope", j.inside_envelope},
                      {"envelope_violation_mm", j.envelope_violation_mm},
                      {"envelope_enforced", j.envelope_enforced}});
  }
  nlohmann::json fits = nlohmann::json::array();
  for (const FitOutcome& f : r.fits) {
    nlohmann::json fit = {
        {"joint", f.joint},
        {"singular_values", point(f.singular_values)},
        {"condition_ratio",
         f.singular_values(0) > 0.0 ? f.singular_values(2) / f.singular_values(0) : 0.0},
        {"frozen_directions", f.frozen_directions},
        {"at_move_limit", f.at_move_limit},
        {"frozen",
         [&] {
           nlohmann::json list = nlohmann::json::array();
           for (const Vec3& d : f.frozen) list.push_back(point(d));
           return list;
         }()},
        {"rms_residual_mm", f.rms_residual_mm},
        {"solver_record", ToJson(f.summary)}};
    if (f.revolute_axis) fit["revolute_axis"] = point(*f.revolute_axis);
    fits.push_back(std::move(fit));
  }
  return {{"command", "synthesize"},
          {"mechanism", r.mechanism},
          {"mechanism_file", r.mechanism_file},
          {"solver", r.solver},
          {"solver_options", r.solver_options},
          {"status", r.status},
          {"message", r.message},
          {"guarded", r.guarded},
          {"scale",
           {{"track", r.scale.track},
            {"wheelbase", r.scale.wheelbase},
            {"camber", r.scale.camber},
            {"toe", r.scale.toe}}},
          {"steering_criterion",
           r.scale.steering.empty()
               ? nlohmann::json(nullptr)
               : nlohmann::json{{"name", r.scale.steering}, {"q", r.scale.q_steering}}},
          {"wall_time_s", r.wall_time_s},
          {"criteria", std::move(criteria)},
          {"joints", std::move(joints)},
          {"fits", std::move(fits)}};
}

void WriteSynthesisTable(const SynthesisResult& r, std::ostream& out) {
  char line[256];
  out << r.mechanism << " synthesized with " << r.solver << " (q: track " << r.scale.track
      << ", wheelbase " << r.scale.wheelbase << ", camber " << r.scale.camber << ", toe "
      << r.scale.toe << (r.scale.steering.empty() ? "" : ", " + r.scale.steering + " ")
      << (r.scale.steering.empty() ? "" : std::to_string(r.scale.q_steering).substr(0, 4))
      << "): " << r.status << (r.message.empty() ? "" : " - " + r.message) << "\n";
  std::snprintf(line, sizeof line, "  %-10s %4s %10s %10s %10s %10s %10s %10s\n", "criterion",
                "unit", "initial", "imposed", "achieved", "reduction", "rms_dev", "max_dev");
  out << line;
  for (const CriterionOutcome& c : r.criteria) {
    const double reduction =
        c.initial_max > 0.0 ? 100.0 * (1.0 - c.achieved_max / c.initial_max) : 0.0;
    std::snprintf(line, sizeof line, "  %-10s %4s %10.4f %10.4f %10.4f %9.1f%% %10.2e %10.2e\n",
                  c.name.c_str(), c.unit.c_str(), c.initial_max, c.imposed_max, c.achieved_max,
                  reduction, c.rms_deviation, c.max_deviation);
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-18s %28s %28s %10s %7s %9s %7s %6s\n", "joint",
                "initial [mm]", "result [mm]", "moved [mm]", "inside", "sv_ratio", "frozen",
                "limit");
  out << line;
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointOutcome& o = r.joints[j];
    const FitOutcome& f = r.fits[j];
    char initial[64], result[64];
    std::snprintf(initial, sizeof initial, "(%.2f, %.2f, %.2f)", o.initial.x(), o.initial.y(),
                  o.initial.z());
    std::snprintf(result, sizeof result, "(%.2f, %.2f, %.2f)", o.result.x(), o.result.y(),
                  o.result.z());
    std::snprintf(line, sizeof line, "  %-18s %28s %28s %10.2f %7s %9.2e %7d %6s\n", o.id.c_str(),
                  initial, result, o.moved_mm, o.inside_envelope ? "yes" : "NO",
                  f.singular_values(0) > 0.0 ? f.singular_values(2) / f.singular_values(0) : 0.0,
                  f.frozen_directions, f.at_move_limit ? "yes" : "no");
    out << line;
  }
}

}  // namespace suspopt
