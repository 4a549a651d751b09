#include "solvers/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "solvers/internal/isolated_solver.h"

namespace suspopt {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kInfinity = 1e19;  // Ipopt's default nlp_*_bound_inf

double ToIpopt(double bound) { return std::max(-kInfinity, std::min(kInfinity, bound)); }

// The problem seen through Ipopt's TNLP interface: dense constraint Jacobian; least squares with
// a residual_sparsity() sparse (IpoptSolver::uses_residual_sparsity).
class ProblemNlp final : public Ipopt::TNLP {
 public:
  ProblemNlp(const CountingProblem& problem, HessianSource hessian)
      : problem_(problem),
        n_(problem.parameter_count()),
        m_(problem.constraint_count()),
        least_squares_(problem.residual_count() > 0 && problem.has_derivatives()),
        sparse_(least_squares_ ? problem.residual_sparsity() : nullptr),
        gauss_newton_(hessian == HessianSource::kGaussNewton),
        gives_hessian_(hessian != HessianSource::kLimitedMemory),
        sparse_exact_(hessian == HessianSource::kExact ? problem.hessian_sparsity() : nullptr) {
    // The Gauss–Newton Hessian JᵀJ of sparse least squares: each residual's pairs of columns.
    if (sparse_ != nullptr && gives_hessian_) {
      row_starts_ = sparse_->RowStarts();
      sparse_hessian_.emplace(LowerTriangleOfGroups(n_, sparse_->cols, row_starts_));
    }
  }

  bool gives_hessian() const { return gives_hessian_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;
    nnz_h_lag = !gives_hessian()  ? 0
                : sparse_exact_   ? static_cast<Index>(sparse_exact_->nonzeros())
                : sparse_hessian_ ? static_cast<Index>(sparse_hessian_->pattern.nonzeros())
                                  : n_ * (n_ + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const Eigen::VectorXd lower = problem_.lower_bounds(), upper = problem_.upper_bounds();
    for (Index i = 0; i < n; ++i) {
      x_l[i] = ToIpopt(lower[i]);
      x_u[i] = ToIpopt(upper[i]);
    }
    if (m > 0) {
      const Eigen::VectorXd cl = problem_.constraint_lower(), cu = problem_.constraint_upper();
      for (Index i = 0; i < m; ++i) {
        g_l[i] = ToIpopt(cl[i]);
        g_u[i] = ToIpopt(cu[i]);
      }
    }
    return true;
  }

  bool get_constraints_linearity(Index m, LinearityType* types) override {
    for (Index i = 0; i < m; ++i) {
      types[i] = problem_.constraint_is_linear(static_cast<int>(i)) ? LINEAR : NON_LINEAR;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    const Eigen::VectorXd start = problem_.start();
    std::copy(start.data(), start.data() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& value) override {
    if (least_squares_) {
      if (!Evaluate(x, false)) return false;
      value = 0.5 * residuals_.squaredNorm();
      return true;
    }
    return problem_.Objective(x, &value, nullptr);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* gradient) override {
    if (least_squares_) {
      if (!Evaluate(x, true)) return false;
      Eigen::Map<Eigen::VectorXd> g(gradient, n_);
      if (sparse_ == nullptr) {
        g = jacobian_.transpose() * residuals_;
        return true;
      }
      g.setZero();
      sparse_->AddTransposeTimes(values_.data(), residuals_.data(), gradient);
      return true;
    }
    double value;
    return problem_.Objective(x, &value, gradient);
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return problem_.Constraints(x, g, nullptr);
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0, k = 0; i < m_; ++i) {
        for (Index j = 0; j < n_; ++j, ++k) {
          rows[k] = i;
          cols[k] = j;
        }
      }
      return true;
    }
    std::vector<double> g(static_cast<std::size_t>(m_));
    return problem_.Constraints(x, g.data(), values);
  }

  bool eval_h(Index, const Number* x, bool, Number objective_factor, Index, const Number* lambda,
              bool, Index, Index* rows, Index* cols, Number* values) override {
    if (sparse_exact_ != nullptr) {
      if (values == nullptr) {
        std::copy(sparse_exact_->rows.begin(), sparse_exact_->rows.end(), rows);
        std::copy(sparse_exact_->cols.begin(), sparse_exact_->cols.end(), cols);
        return true;
      }
      return problem_.SparseLagrangianHessian(x, objective_factor, lambda, values);
    }
    if (sparse_hessian_) {
      const SparsityPattern& pattern = sparse_hessian_->pattern;
      if (values == nullptr) {
        std::copy(pattern.rows.begin(), pattern.rows.end(), rows);
        std::copy(pattern.cols.begin(), pattern.cols.end(), cols);
        return true;
      }
      if (!Evaluate(x, true)) return false;
      std::fill(values, values + pattern.nonzeros(), 0.0);
      const std::vector<std::size_t>& entry = sparse_hessian_->entry_of_pair;
      std::size_t pair = 0;
      for (std::size_t i = 0; i + 1 < row_starts_.size(); ++i) {
        for (std::size_t a = row_starts_[i]; a < row_starts_[i + 1]; ++a) {
          for (std::size_t b = row_starts_[i]; b <= a; ++b, ++pair) {
            values[entry[pair]] += objective_factor * values_[a] * values_[b];
          }
        }
      }
      return true;
    }
    if (values == nullptr) {
      for (Index i = 0, k = 0; i < n_; ++i) {
        for (Index j = 0; j <= i; ++j, ++k) {
          rows[k] = i;
          cols[k] = j;
        }
      }
      return true;
    }
    if (gauss_newton_) {
      if (!Evaluate(x, true)) return false;
      const Eigen::MatrixXd h = objective_factor * (jacobian_.transpose() * jacobian_);
      for (Index i = 0, k = 0; i < n_; ++i) {
        for (Index j = 0; j <= i; ++j, ++k) values[k] = h(i, j);
      }
      return true;
    }
    std::vector<double> dense(static_cast<std::size_t>(n_ * n_));
    if (!problem_.LagrangianHessian(x, objective_factor, lambda, dense.data())) return false;
    for (Index i = 0, k = 0; i < n_; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) values[k] = dense[static_cast<std::size_t>(i * n_ + j)];
    }
    return true;
  }

  // Ends the solve (User_Requested_Stop) once the evaluation budget is spent.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !problem_.budget_exhausted();
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number objective,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_status = status;
    solution.assign(x, x + n);
    final_objective = objective;
  }

  Ipopt::SolverReturn final_status = Ipopt::INTERNAL_ERROR;
  std::vector<double> solution;
  double final_objective = 0.0;

 private:
  // The residuals (and with `with_jacobian` the Jacobian) at x, evaluated unless they are the
  // last ones'; false outside the problem's domain.
  bool Evaluate(const Number* x, bool with_jacobian) {
    const Eigen::Map<const Eigen::VectorXd> point(x, n_);
    const bool same = valid_ && x_.size() == n_ && x_ == point;
    if (same && (has_jacobian_ || !with_jacobian)) return true;
    x_ = point;
    residuals_.resize(problem_.residual_count());
    if (sparse_ != nullptr) {
      if (with_jacobian) values_.resize(sparse_->nonzeros());
      valid_ =
          problem_.SparseResiduals(x, residuals_.data(), with_jacobian ? values_.data() : nullptr);
      has_jacobian_ = valid_ && with_jacobian;
      return valid_;
    }
    if (with_jacobian) jacobian_.resize(problem_.residual_count(), n_);
    valid_ = problem_.Residuals(x, residuals_.data(), with_jacobian ? jacobian_.data() : nullptr);
    has_jacobian_ = valid_ && with_jacobian;
    return valid_;
  }

  const CountingProblem& problem_;
  const Index n_;
  const Index m_;
  const bool least_squares_;
  const SparsityPattern* const sparse_;  // the residuals' Jacobian pattern, or dense
  const bool gauss_newton_;
  const bool gives_hessian_;
  std::optional<GroupPairs> sparse_hessian_;   // JᵀJ's pattern, or none
  std::vector<std::size_t> row_starts_;        // the Jacobian's rows' first values
  const SparsityPattern* const sparse_exact_;  // the problem's exact Hessian pattern, or dense
  Eigen::VectorXd x_;
  Eigen::VectorXd residuals_;
  std::vector<double> values_;  // sparse: the Jacobian's values
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian_;
  bool valid_ = false;
  bool has_jacobian_ = false;
};

SolverStatus StatusOf(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return SolverStatus::kConverged;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::User_Requested_Stop:  // only the budget callback stops a solve
      return SolverStatus::kIterationLimit;
    case Ipopt::Infeasible_Problem_Detected:
      return SolverStatus::kInfeasible;
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Invalid_Number_Detected:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Diverging_Iterates:
      return SolverStatus::kNumericalFailure;
    default:
      return SolverStatus::kFailed;
  }
}

std::string MessageOf(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction becomes too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "user requested stop";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum number of iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "invalid problem definition";
    case Ipopt::Invalid_Option:
      return "invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "invalid number (NaN or Inf) detected";
    case Ipopt::Unrecoverable_Exception:
      return "unrecoverable exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "non-Ipopt exception thrown";
    case Ipopt::Insufficient_Memory:
      return "insufficient memory";
    case Ipopt::Internal_Error:
      return "internal error";
  }
  return "unknown Ipopt status";
}

std::mutex& IpoptMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

struct IpoptSolver::Application {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::ApplicationReturnStatus initialized = Ipopt::Internal_Error;
};

std::string ToString(IpoptHessian hessian) {
  switch (hessian) {
    case IpoptHessian::kBest:
      return "exact where the problem gives one, else Gauss-Newton for least squares, else L-BFGS";
    case IpoptHessian::kGaussNewton:
      return "Gauss-Newton for least squares, else exact where given, else L-BFGS";
    case IpoptHessian::kLimitedMemory:
      return "limited-memory (L-BFGS)";
  }
  return "unknown";
}

IpoptSolver::IpoptSolver(IpoptOptions options, std::string name)
    : options_(options), name_(std::move(name)), application_(std::make_unique<Application>()) {
  const std::lock_guard<std::mutex> lock(IpoptMutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Keep bounds and inequality constraints exact rather than relaxed by 1e-8 relative.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
  app->Options()->SetNumericValue("tol", options_.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options_.constraint_tolerance);
  application_->initialized = app->Initialize("");  // "": never read an ipopt.opt file
  application_->app = app;
}

IpoptSolver::~IpoptSolver() {
  const std::lock_guard<std::mutex> lock(IpoptMutex());
  application_.reset();
}

std::string IpoptSolver::Unsupported(const Problem& problem) const {
  if (!problem.has_derivatives())
    return "ipopt here needs exact derivatives; '" + problem.name() + "' has none";
  return {};
}

std::string ToString(HessianSource source) {
  switch (source) {
    case HessianSource::kExact:
      return "exact";
    case HessianSource::kGaussNewton:
      return "gauss-newton";
    case HessianSource::kLimitedMemory:
      return "limited-memory";
  }
  return "unknown";
}

HessianSource IpoptSolver::HessianFor(const Problem& problem) const {
  const bool gauss_newton_possible = problem.is_least_squares() && problem.has_derivatives();
  // Sparse least squares: the Gauss–Newton Hessian, sparse, in place of a dense exact one.
  if (gauss_newton_possible && problem.residual_sparsity() != nullptr &&
      options_.hessian != IpoptHessian::kLimitedMemory) {
    return HessianSource::kGaussNewton;
  }
  const HessianSource otherwise =
      problem.has_hessian() ? HessianSource::kExact : HessianSource::kLimitedMemory;
  switch (options_.hessian) {
    case IpoptHessian::kBest:
      if (problem.has_hessian()) return HessianSource::kExact;
      return gauss_newton_possible ? HessianSource::kGaussNewton : HessianSource::kLimitedMemory;
    case IpoptHessian::kGaussNewton:
      return gauss_newton_possible ? HessianSource::kGaussNewton : otherwise;
    case IpoptHessian::kLimitedMemory:
      return HessianSource::kLimitedMemory;
  }
  return HessianSource::kLimitedMemory;
}

nlohmann::json IpoptSolver::options() const {
  return {{"hessian", ToString(options_.hessian)},
          {"linear_solver", "mumps"},
          {"max_iter", options_.max_iterations},
          {"tol", options_.tolerance},
          {"constr_viol_tol", options_.constraint_tolerance}};
}

void IpoptSolver::Minimize(const CountingProblem& problem, const SolveLimits&,
                           SolverSummary* summary) const {
  const HessianSource hessian = HessianFor(problem);
  Ipopt::SmartPtr<ProblemNlp> nlp = new ProblemNlp(problem, hessian);
  const bool exact = hessian != HessianSource::kLimitedMemory;
  {
    const std::lock_guard<std::mutex> lock(IpoptMutex());
    const Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = application_->app;
    if (application_->initialized != Ipopt::Solve_Succeeded) {
      summary->status = SolverStatus::kFailed;
      summary->message = "Ipopt failed to initialise";
      return;
    }
    app->Options()->SetStringValue("hessian_approximation", exact ? "exact" : "limited-memory");
    const Ipopt::ApplicationReturnStatus status =
        app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
    summary->status = StatusOf(status);
    summary->message = MessageOf(status) + " (" + ToString(hessian) + " Hessian)";
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
      summary->iterations = stats->IterationCount();
    }
  }
  if (nlp->solution.size() == static_cast<std::size_t>(problem.parameter_count())) {
    summary->parameters = Eigen::Map<const Eigen::VectorXd>(
        nlp->solution.data(), static_cast<Eigen::Index>(nlp->solution.size()));
  } else if (summary->status == SolverStatus::kConverged) {
    summary->status = SolverStatus::kFailed;
    summary->message += "; Ipopt returned no solution";
  }
}

namespace {

std::unique_ptr<Solver> MakeIpopt(const std::string& name, IpoptHessian general, IpoptHessian whole,
                                  const SolverSettings& settings, SolverUse use) {
  IpoptOptions options;
  options.hessian = use == SolverUse::kWholeMechanism ? whole : general;
  if (use == SolverUse::kWholeMechanism) {
    options.max_iterations = 1000;
    options.tolerance = 1e-8;
  }
  if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
  auto ipopt = std::make_unique<IpoptSolver>(options, name);
  if (!settings.isolate_ipopt) return ipopt;
  // MUMPS can abort the process: each Ipopt solve runs in a child of its own.
  return std::make_unique<IsolatedSolver>(std::move(ipopt));
}

}  // namespace

void RegisterIpoptSolvers(SolverRegistry& registry) {
  const auto add = [&](const char* name, const char* help, std::vector<SolverUse> uses,
                       IpoptHessian general, IpoptHessian whole) {
    registry.Add({.name = name,
                  .help = help,
                  .uses = std::move(uses),
                  .make = [name, general, whole](const SolverSettings& s, SolverUse use) {
                    return MakeIpopt(name, general, whole, s, use);
                  }});
  };
  add("ipopt",
      "Ipopt (MUMPS) with bounds and constraints: the exact Hessian where the problem gives one, "
      "else Gauss-Newton for least squares, else L-BFGS",
      {SolverUse::kGeneral, SolverUse::kWholeMechanism}, IpoptHessian::kBest,
      IpoptHessian::kGaussNewton);
  add("ipopt-gn", "Ipopt with the Gauss-Newton Hessian of least squares", {SolverUse::kGeneral},
      IpoptHessian::kGaussNewton, IpoptHessian::kGaussNewton);
  add("ipopt-lbfgs", "Ipopt with an L-BFGS Hessian",
      {SolverUse::kGeneral, SolverUse::kWholeMechanism}, IpoptHessian::kLimitedMemory,
      IpoptHessian::kLimitedMemory);
}

}  // namespace suspopt
