#include "solvers/nlopt_solver.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "core/common/error.h"

namespace suspopt {
namespace {

struct Algorithm {
  const char* name;
  nlopt::algorithm id;
  bool gradient;
  bool constraints;
  bool global;
};

constexpr Algorithm kAlgorithms[] = {
    {"slsqp", nlopt::LD_SLSQP, true, true, false},
    {"cobyla", nlopt::LN_COBYLA, false, true, false},
    {"bobyqa", nlopt::LN_BOBYQA, false, false, false},
    {"isres", nlopt::GN_ISRES, false, true, true},
    {"crs2", nlopt::GN_CRS2_LM, false, false, true},
};

const Algorithm& Find(const std::string& name) {
  for (const Algorithm& a : kAlgorithms) {
    if (name == a.name) return a;
  }
  throw InputError("unknown NLopt algorithm '" + name +
                   "' (expected slsqp, cobyla, bobyqa, isres or crs2)");
}

// One scalar row of the NLopt constraints: sign · (c_index − bound) ≤ 0 (or = 0).
struct Row {
  int index;
  double sign;
  double bound;
};

struct Context {
  const CountingProblem* problem;
  std::vector<Row> inequality;
  std::vector<Row> equality;
};

// NLopt's methods cannot reject a point: a failed evaluation stops the solve (kNumericalFailure),
// and so does a spent budget (kIterationLimit, from the protocol).
double ObjectiveCallback(unsigned n, const double* x, double* gradient, void* data) {
  auto* context = static_cast<Context*>(data);
  if (context->problem->budget_exhausted()) throw nlopt::forced_stop();
  double value = 0.0;
  if (!context->problem->Objective(x, &value, gradient)) throw nlopt::forced_stop();
  (void)n;
  return value;
}

void ConstraintRows(const Context& context, const std::vector<Row>& rows, unsigned n,
                    double* result, const double* x, double* gradient) {
  const Problem& problem = *context.problem;
  const int m = problem.constraint_count();
  std::vector<double> c(static_cast<std::size_t>(m));
  std::vector<double> jacobian(gradient != nullptr ? static_cast<std::size_t>(m) * n : 0);
  if (!problem.Constraints(x, c.data(), gradient != nullptr ? jacobian.data() : nullptr)) {
    throw nlopt::forced_stop();
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    result[r] = row.sign * (c[static_cast<std::size_t>(row.index)] - row.bound);
    if (gradient != nullptr) {
      for (unsigned j = 0; j < n; ++j) {
        gradient[r * n + j] = row.sign * jacobian[static_cast<std::size_t>(row.index) * n + j];
      }
    }
  }
}

void InequalityCallback(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                        void* data) {
  (void)m;
  const auto* context = static_cast<const Context*>(data);
  ConstraintRows(*context, context->inequality, n, result, x, gradient);
}

void EqualityCallback(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                      void* data) {
  (void)m;
  const auto* context = static_cast<const Context*>(data);
  ConstraintRows(*context, context->equality, n, result, x, gradient);
}

}  // namespace

NloptSolver::NloptSolver(NloptOptions options) : options_(std::move(options)) {
  Find(options_.algorithm);  // validates the name
}

const std::vector<std::string>& NloptSolver::Algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Algorithm& a : kAlgorithms) n.emplace_back(a.name);
    return n;
  }();
  return names;
}

bool NloptSolver::handles_constraints() const { return Find(options_.algorithm).constraints; }

std::string NloptSolver::Unsupported(const Problem& problem) const {
  const Algorithm& a = Find(options_.algorithm);
  if (problem.parameter_count() == 0) return "the problem has no parameters";
  if (a.gradient && !problem.has_derivatives()) {
    return name() + " needs exact gradients; '" + problem.name() + "' has none";
  }
  if (!a.constraints && problem.has_constraints()) {
    return name() + " handles bounds only; '" + problem.name() + "' has general constraints";
  }
  if (a.global && !(problem.lower_bounds().allFinite() && problem.upper_bounds().allFinite())) {
    return name() + " is a global method and needs finite bounds on every parameter; '" +
           problem.name() + "' has unbounded ones";
  }
  return {};
}

nlohmann::json NloptSolver::options() const {
  const Algorithm& a = Find(options_.algorithm);
  return {{"algorithm", a.name},
          {"max_evaluations",
           options_.max_evaluations > 0 ? options_.max_evaluations : (a.global ? 200000 : 20000)},
          {"xtol_rel", options_.relative_x_tolerance},
          {"ftol_rel", options_.relative_f_tolerance},
          {"constraint_tolerance", options_.constraint_tolerance},
          {"seed", options_.seed},
          {"iterations_are_evaluations", true}};
}

namespace {

// The problem's constraint rows as NLopt's: an equal pair of bounds an equality, each finite bound
// otherwise an inequality.
void SplitConstraints(const Problem& problem, Context* context) {
  if (!problem.has_constraints()) return;
  const Eigen::VectorXd cl = problem.constraint_lower(), cu = problem.constraint_upper();
  for (int i = 0; i < problem.constraint_count(); ++i) {
    if (cl[i] == cu[i]) {
      context->equality.push_back({i, 1.0, cl[i]});
      continue;
    }
    if (std::isfinite(cl[i])) context->inequality.push_back({i, -1.0, cl[i]});
    if (std::isfinite(cu[i])) context->inequality.push_back({i, 1.0, cu[i]});
  }
}

// NLopt's algorithm `a` on the problem of `context` (which outlives it), its bounds, constraints
// and tolerances set, at most `max_evaluations` evaluations.
nlopt::opt Configured(const Algorithm& a, const NloptOptions& options, const Problem& problem,
                      Context* context, int max_evaluations) {
  const Eigen::VectorXd lower = problem.lower_bounds(), upper = problem.upper_bounds();
  nlopt::opt opt(a.id, static_cast<unsigned>(problem.parameter_count()));
  opt.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + lower.size()));
  opt.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + upper.size()));
  opt.set_min_objective(ObjectiveCallback, context);
  if (!context->inequality.empty()) {
    opt.add_inequality_mconstraint(
        InequalityCallback, context,
        std::vector<double>(context->inequality.size(), options.constraint_tolerance));
  }
  if (!context->equality.empty()) {
    opt.add_equality_mconstraint(
        EqualityCallback, context,
        std::vector<double>(context->equality.size(), options.constraint_tolerance));
  }
  opt.set_xtol_rel(options.relative_x_tolerance);
  opt.set_ftol_rel(options.relative_f_tolerance);
  opt.set_maxeval(max_evaluations);
  return opt;
}

void SetOutcome(nlopt::result result, SolverSummary* summary) {
  switch (result) {
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED:
      summary->status = SolverStatus::kIterationLimit;
      summary->message = "evaluation limit reached";
      break;
    case nlopt::FTOL_REACHED:
      summary->status = SolverStatus::kConverged;
      summary->message = "relative f tolerance reached";
      break;
    case nlopt::XTOL_REACHED:
      summary->status = SolverStatus::kConverged;
      summary->message = "relative x tolerance reached";
      break;
    default:
      summary->status = SolverStatus::kConverged;
      summary->message = "success";
  }
}

}  // namespace

void NloptSolver::Minimize(const CountingProblem& problem, const SolveLimits& limits,
                           SolverSummary* summary) const {
  const Algorithm& a = Find(options_.algorithm);
  const Eigen::VectorXd start = problem.start();
  Context context{&problem, {}, {}};
  SplitConstraints(problem, &context);
  int max_evaluations =
      options_.max_evaluations > 0 ? options_.max_evaluations : (a.global ? 200000 : 20000);
  if (limits.max_evaluations > 0)
    max_evaluations = std::min(max_evaluations, limits.max_evaluations);
  std::vector<double> x(start.data(), start.data() + start.size());
  double value = 0.0;
  try {
    nlopt::srand(options_.seed);
    nlopt::opt opt = Configured(a, options_, problem, &context, max_evaluations);
    SetOutcome(opt.optimize(x, value), summary);
  } catch (const nlopt::roundoff_limited&) {
    summary->status = SolverStatus::kConverged;
    summary->message = "roundoff-limited: no further progress possible in floating point";
  } catch (const nlopt::forced_stop&) {
    if (problem.budget_exhausted()) {
      summary->status = SolverStatus::kIterationLimit;
      summary->message = "the evaluation budget is spent";
    } else {
      summary->status = SolverStatus::kNumericalFailure;
      summary->message = "the problem could not be evaluated (NaN or domain error)";
    }
  } catch (const std::exception& e) {
    summary->status = SolverStatus::kFailed;
    summary->message = std::string("NLopt failed: ") + e.what();
  }
  summary->parameters =
      Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

void RegisterNloptSolvers(SolverRegistry& registry) {
  for (const std::string& algorithm : NloptSolver::Algorithms()) {
    std::vector<SolverUse> uses = {SolverUse::kGeneral};
    const bool whole = algorithm == "slsqp" || algorithm == "bobyqa";
    if (whole) uses.push_back(SolverUse::kWholeMechanism);
    registry.Add({.name = "nlopt-" + algorithm,
                  .help = "NLopt " + algorithm + " (--max-iterations counts its evaluations)",
                  .uses = std::move(uses),
                  .make = [algorithm](const SolverSettings& settings, SolverUse use) {
                    NloptOptions options;
                    options.algorithm = algorithm;
                    if (use == SolverUse::kWholeMechanism) {
                      // NLopt counts evaluations: a BOBYQA run needs a few hundred per parameter.
                      options.max_evaluations = 20000;
                      options.relative_x_tolerance = 1e-10;
                      options.relative_f_tolerance = 1e-12;
                    }
                    if (settings.max_iterations > 0)
                      options.max_evaluations = settings.max_iterations;
                    if (settings.seed) options.seed = *settings.seed;
                    return std::make_unique<NloptSolver>(options);
                  }});
  }
}

}  // namespace suspopt
