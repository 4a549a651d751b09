// suspopt.Problem, suspopt.solve and suspopt.bench (docs/python.md "Problems of your own"): a
// problem written in Python (residuals, or a scalar objective, with optional derivatives as numpy
// arrays) solved by any of the library's solvers through the one solve protocol, or by a grid of
// them through the benchmark harness. The solve runs without the GIL;
// each evaluation takes it for its Python call only. A Python exception in a callback ends that
// evaluation as failed (the solver sees a point outside the domain) and is raised again, with its
// traceback, when the solve returns.
#include "python/problem_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "benchmarks/bench_report.h"
#include "benchmarks/harness.h"
#include "benchmarks/suite.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/interrupt.h"
#include "core/common/names.h"
#include "core/opt/problem.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "solvers/solver_registry.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace suspopt::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::VectorXd VectorOf(const py::object& values, const std::string& what) {
  const Array a = Array::ensure(values);
  if (!a || a.ndim() != 1) throw InputError(what + " must be a one-dimensional array of numbers");
  Eigen::VectorXd v(a.shape(0));
  std::copy(a.data(), a.data() + a.shape(0), v.data());
  return v;
}

// The problem as the solvers see it. Immutable but for the first Python error of a solve, kept
// under a lock until the solve returns (thread_safety kNone: the solvers call it from the solving
// thread only).
class PythonProblem final : public Problem {
 public:
  PythonProblem(std::string name, Eigen::VectorXd start, py::object residuals, py::object jacobian,
                py::object objective, py::object gradient, std::optional<Eigen::VectorXd> lower,
                std::optional<Eigen::VectorXd> upper)
      : name_(std::move(name)),
        start_(std::move(start)),
        residuals_(std::move(residuals)),
        jacobian_(std::move(jacobian)),
        objective_(std::move(objective)),
        gradient_(std::move(gradient)) {
    if (const std::string problem = TextProblem(name_, "the problem name", 128); !problem.empty()) {
      throw InputError(problem);
    }
    const int n = static_cast<int>(start_.size());
    if (n == 0 || n > 100000) throw InputError("start must have 1 to 100000 parameters");
    if (!start_.allFinite()) throw InputError("start has a non-finite entry");
    if (residuals_.is_none() == objective_.is_none()) {
      throw InputError("give exactly one of residuals= and objective=");
    }
    if (!residuals_.is_none() && !gradient_.is_none()) {
      throw InputError("gradient= goes with objective=; a least-squares problem gives jacobian=");
    }
    if (!objective_.is_none() && !jacobian_.is_none()) {
      throw InputError("jacobian= goes with residuals=; a scalar objective gives gradient=");
    }
    lower_ = lower.value_or(Eigen::VectorXd::Constant(n, -kInfinity));
    upper_ = upper.value_or(Eigen::VectorXd::Constant(n, kInfinity));
    if (lower_.size() != n || upper_.size() != n) {
      throw InputError("lower and upper must have as many entries as start (" + std::to_string(n) +
                       ")");
    }
    if ((lower_.array() > upper_.array()).any() || lower_.array().isNaN().any() ||
        upper_.array().isNaN().any()) {
      throw InputError("every lower bound must be a number at most its upper bound");
    }
    if (!residuals_.is_none()) {
      // The residual count, from the start.
      residual_count_ =
          static_cast<int>(VectorOf(residuals_(ToArray(start_)), "residuals(x)").size());
      if (residual_count_ == 0) throw InputError("residuals(start) returned no residual");
    }
  }

  std::string name() const override { return name_; }
  int parameter_count() const override { return static_cast<int>(start_.size()); }
  Eigen::VectorXd start() const override { return start_; }
  int residual_count() const override { return residual_count_; }
  bool has_derivatives() const override {
    return residuals_.is_none() ? !gradient_.is_none() : !jacobian_.is_none();
  }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  ThreadSafety thread_safety() const override { return ThreadSafety::kNone; }

  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if (residuals_.is_none()) return Problem::Residuals(x, residuals, jacobian);
    return Call([&] {
      const Array at = ToArray(Eigen::Map<const Eigen::VectorXd>(x, parameter_count()));
      Fill(residuals_(at), residual_count_, 0, residuals, "residuals(x)");
      if (jacobian != nullptr) {
        Fill(jacobian_(at), residual_count_, parameter_count(), jacobian, "jacobian(x)");
      }
    });
  }

  bool Objective(const double* x, double* value, double* gradient) const override {
    if (objective_.is_none()) return Problem::Objective(x, value, gradient);
    return Call([&] {
      const Array at = ToArray(Eigen::Map<const Eigen::VectorXd>(x, parameter_count()));
      *value = NumberOf(objective_(at), "objective(x)");
      if (gradient != nullptr) Fill(gradient_(at), parameter_count(), 0, gradient, "gradient(x)");
    });
  }

  // The first Python error since the last call, or null; clears it.
  std::unique_ptr<py::error_already_set> TakeError() const {
    std::lock_guard lock(mutex_);
    return std::move(error_);
  }

  // One solve at a time: the kept error belongs to it. Throws InputError when another thread is
  // solving the problem now.
  class Solving {
   public:
    explicit Solving(const PythonProblem& problem) : problem_(problem) {
      if (problem_.solving_.exchange(true)) {
        throw InputError("problem " + Quoted(problem_.name()) +
                         " is being solved by another thread: give each thread its own Problem");
      }
    }
    ~Solving() { problem_.solving_.store(false); }
    Solving(const Solving&) = delete;
    Solving& operator=(const Solving&) = delete;

   private:
    const PythonProblem& problem_;
  };

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  static Array ToArray(const Eigen::Ref<const Eigen::VectorXd>& x) {
    Array a(x.size());
    std::copy(x.data(), x.data() + x.size(), a.mutable_data());
    return a;
  }

  // The float of what a callback returned; TypeError naming `what` when it is no number.
  static double NumberOf(const py::object& value, const char* what) {
    if (!PyFloat_Check(value.ptr()) && !PyLong_Check(value.ptr()) &&
        !PyObject_HasAttrString(value.ptr(), "__float__")) {
      throw py::type_error(std::string(what) + " must return a number, not " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    }
    return py::float_(value).cast<double>();
  }

  // Copies `values` into `out`: `rows` numbers, or with `cols` > 0 a (rows, cols) array in C
  // order; throws ValueError on another shape.
  static void Fill(const py::object& values, int rows, int cols, double* out,
                   const std::string& what) {
    const Array a = Array::ensure(values);
    const bool vector = cols == 0;
    if (!a || (vector ? !(a.ndim() == 1 && a.shape(0) == rows)
                      : !(a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols))) {
      throw py::value_error(what + " must return an array of shape (" + std::to_string(rows) +
                            (vector ? "," : ", " + std::to_string(cols)) + ")");
    }
    std::copy(a.data(), a.data() + a.size(), out);
  }

  // Runs `evaluate` with the GIL; a Python error (or a wrong shape) fails the evaluation and is
  // kept for the caller of the solve. One that is no Exception (KeyboardInterrupt, SystemExit)
  // also stops the solve now (core/common/interrupt.h).
  template <class Evaluate>
  bool Call(Evaluate&& evaluate) const {
    py::gil_scoped_acquire gil;
    try {
      evaluate();
      return true;
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_Exception)) RequestInterrupt();
      Keep(std::make_unique<py::error_already_set>(std::move(e)));
    } catch (const py::builtin_exception& e) {  // a wrong shape; a value that is no number
      e.set_error();
      Keep(std::make_unique<py::error_already_set>());
    }
    return false;
  }
  void Keep(std::unique_ptr<py::error_already_set> error) const {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
  }

  std::string name_;
  Eigen::VectorXd start_;
  py::object residuals_, jacobian_, objective_, gradient_;
  Eigen::VectorXd lower_, upper_;
  int residual_count_ = 0;
  mutable std::mutex mutex_;
  mutable std::unique_ptr<py::error_already_set> error_;
  mutable std::atomic<bool> solving_{false};
};

// After a solve: the callback's error first (a KeyboardInterrupt raised in it stays itself),
// then an interrupt requested by Ctrl-C.
void RaiseAfterSolve(const PythonProblem& problem) {
  if (std::unique_ptr<py::error_already_set> error = problem.TakeError()) {
    ClearInterrupt();
    throw std::move(*error);
  }
  RaiseIfInterrupted();
}

struct SolveOutcome {
  SolverSummary summary;
};

SolveOutcome Solve(const PythonProblem& problem, const std::string& solver_name,
                   int max_evaluations) {
  if (max_evaluations < 0) throw InputError("max_evaluations must be 0 (no budget) or more");
  // In this process (the library's default): a forked child would call into a copy of the
  // interpreter that another thread may have left locked.
  const std::unique_ptr<Solver> solver = MakeSolver(solver_name);
  const PythonProblem::Solving solving(problem);
  const InterruptScope scope;
  SolverSummary summary;
  {
    py::gil_scoped_release release;
    summary = solver->Solve(problem, {.max_evaluations = max_evaluations});
  }
  RaiseAfterSolve(problem);
  return {std::move(summary)};
}

struct BenchOutcome {
  std::vector<bench::RunRecord> runs;
};

// The solvers named, in this process (see Solve), or every registered one.
std::vector<std::unique_ptr<Solver>> SolversNamed(const std::vector<std::string>& names) {
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : names.empty() ? SolverNames() : names) {
    solvers.push_back(MakeSolver(name));
  }
  return solvers;
}

BenchOutcome Bench(const std::vector<std::shared_ptr<PythonProblem>>& problems,
                   const std::vector<std::string>& solver_names,
                   const std::vector<double>& best_costs, const std::string& suite, int repeat,
                   double time_limit_s, const std::string& out) {
  if (problems.empty()) throw InputError("bench needs at least one problem");
  CheckItems(solver_names, "solvers", /*required=*/false);
  CheckedPath(out);
  if (!best_costs.empty() && best_costs.size() != problems.size()) {
    throw InputError("best_costs: " + std::to_string(problems.size()) +
                     " values expected (one per problem), got " +
                     std::to_string(best_costs.size()));
  }
  if (const std::string problem = PartNameProblem(suite); !problem.empty()) {
    throw InputError("suite: " + problem);
  }
  if (repeat < 1 || repeat > 1000) throw InputError("repeat must be 1 to 1000");
  if (!(time_limit_s > 0.0 && time_limit_s <= 86400.0)) {
    throw InputError("time_limit_s must be in (0, 86400]");
  }
  std::vector<bench::BenchCase> cases;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    // Solved: converged, and within 1e-6 (relative, absolute below 1) of the best cost if known.
    const std::optional<double> best =
        best_costs.empty() ? std::nullopt : std::optional(best_costs[k]);
    const auto error = [best](const SolverSummary& s) { return std::abs(s.final_cost - *best); };
    cases.push_back(bench::CaseFromProblem(
        problems[k], suite, "start",
        [best, error](const SolverSummary& s) {
          return best ? nlohmann::json{{"f_error", error(s)}} : nlohmann::json::object();
        },
        [best, error](const SolverSummary& s) {
          return s.converged() && (!best || error(s) <= 1e-6 * std::max(1.0, std::abs(*best)));
        }));
  }
  const std::vector<std::unique_ptr<Solver>> solvers = SolversNamed(solver_names);
  std::vector<const Solver*> grid;
  for (const auto& s : solvers) grid.push_back(s.get());
  std::vector<std::unique_ptr<PythonProblem::Solving>> solving;
  for (const auto& problem : problems) {
    // The same problem twice in the list is one problem, solved in turn.
    const bool seen = std::any_of(problems.begin(), problems.begin() + solving.size(),
                                  [&](const auto& p) { return p == problem; });
    solving.push_back(seen ? nullptr : std::make_unique<PythonProblem::Solving>(*problem));
  }
  const InterruptScope scope;
  BenchOutcome outcome;
  {
    // In this process: the harness' forked children would call into copies of the interpreter.
    py::gil_scoped_release release;
    const auto started = std::chrono::steady_clock::now();
    bench::HarnessOptions options;
    options.repeat = repeat;
    options.time_limit_s = time_limit_s;
    options.isolate = false;
    outcome.runs = bench::RunGrid(cases, grid, options, nullptr);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!out.empty()) {
      bench::WriteReports(outcome.runs, wall, nlohmann::json{{"written_by", "suspopt.bench"}}, out);
    }
  }
  for (const auto& problem : problems) RaiseAfterSolve(*problem);
  return outcome;
}

py::array_t<double> ArrayOf(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

}  // namespace

void AddProblemBindings(py::module_& m) {
  py::class_<PythonProblem, std::shared_ptr<PythonProblem>>(
      m, "Problem",
      "A problem written in Python: minimise ½‖residuals(x)‖² or objective(x) within bounds.")
      .def(py::init([](std::string name, const py::object& start, py::object residuals,
                       py::object jacobian, py::object objective, py::object gradient,
                       const py::object& lower, const py::object& upper) {
             const auto bound = [](const py::object& b, const std::string& what) {
               return b.is_none() ? std::nullopt : std::optional(VectorOf(b, what));
             };
             return std::make_shared<PythonProblem>(std::move(name), VectorOf(start, "start"),
                                                    std::move(residuals), std::move(jacobian),
                                                    std::move(objective), std::move(gradient),
                                                    bound(lower, "lower"), bound(upper, "upper"));
           }),
           "name"_a, "start"_a, py::kw_only(), "residuals"_a = py::none(),
           "jacobian"_a = py::none(), "objective"_a = py::none(), "gradient"_a = py::none(),
           "lower"_a = py::none(), "upper"_a = py::none(),
           R"(A problem for suspopt.solve.

start: the first guess (n numbers).
residuals(x) -> m numbers, with optionally jacobian(x) -> (m, n): least squares; or
objective(x) -> a number, with optionally gradient(x) -> n numbers. Without derivatives
only the derivative-free solvers apply (nlopt-bobyqa, ...).
lower, upper: bounds (n numbers each, +-inf where free).
Raises InputError for a start, bounds or callables that do not make a problem.)")
      .def_property_readonly("name", &PythonProblem::name)
      .def_property_readonly("parameter_count", &PythonProblem::parameter_count)
      .def_property_readonly("residual_count", &PythonProblem::residual_count)
      .def_property_readonly("has_derivatives", &PythonProblem::has_derivatives);

  py::class_<SolveOutcome>(m, "SolveResult", "The record of one solve (the solve protocol's).")
      .def_property_readonly("solver", [](const SolveOutcome& o) { return o.summary.solver; })
      .def_property_readonly(
          "status", [](const SolveOutcome& o) { return ToString(o.summary.status); },
          "'converged', 'iteration_limit', 'failed', 'unsupported', ...")
      .def_property_readonly("converged",
                             [](const SolveOutcome& o) { return o.summary.converged(); })
      .def_property_readonly(
          "x", [](const SolveOutcome& o) { return ArrayOf(o.summary.parameters); },
          "The solver's result (empty when it returned none).")
      .def_property_readonly(
          "cost", [](const SolveOutcome& o) { return o.summary.final_cost; },
          "f at x: ½‖r‖² for least squares.")
      .def_property_readonly("initial_cost",
                             [](const SolveOutcome& o) { return o.summary.initial_cost; })
      .def_property_readonly("iterations",
                             [](const SolveOutcome& o) { return o.summary.iterations; })
      .def_property_readonly(
          "evaluations",
          [](const SolveOutcome& o) { return o.summary.evaluations.function_evaluations(); },
          "Function evaluations the solver made (the protocol's count).")
      .def_property_readonly("message", [](const SolveOutcome& o) { return o.summary.message; })
      .def("__repr__", [](const SolveOutcome& o) { return o.summary.BriefReport(); });

  m.def("solve", &Solve, "problem"_a, "solver"_a = "ceres", py::kw_only(), "max_evaluations"_a = 0,
        R"(Solves `problem` with the solver named `solver` (suspopt.solver_names()), through the
solve protocol: evaluations counted, sizes checked, a complete record returned.

A solver that does not apply to the problem (e.g. ceres without derivatives) returns status
'unsupported'; an exception raised by a callback is raised again here. Ipopt runs in this
process. Raises InputError for an unknown solver.)");

  py::class_<BenchOutcome>(m, "BenchResult", "What suspopt.bench returns: one record per run.")
      .def_property_readonly(
          "records",
          [](const BenchOutcome& o) {
            py::list records;
            const py::object loads = py::module_::import("json").attr("loads");
            for (const bench::RunRecord& r : o.runs) records.append(loads(ToJson(r).dump()));
            return records;
          },
          "Every (problem, solver) run as results.json records it (docs/benchmarks.md).")
      .def(
          "table", [](const BenchOutcome& o) { return bench::SummaryTable(o.runs).Aligned(); },
          "The summary table `suspopt bench` prints.");

  m.def("bench", &Bench, "problems"_a, "solvers"_a = std::vector<std::string>{}, py::kw_only(),
        "best_costs"_a = std::vector<double>{}, "suite"_a = "python", "repeat"_a = 1,
        "time_limit_s"_a = 30.0, "out"_a = "",
        R"(Runs every problem with every solver through the benchmark harness, as a custom suite.

solvers: names of suspopt.solver_names() (empty: all); those that do not take a problem are
    recorded as unsupported without running.
best_costs: the known optimum of each problem: a run is solved when it converges within 1e-6
    of it (relative above 1), and records f_error = |f - f*|; without: when it converges.
suite, repeat, time_limit_s: the records' suite name, the runs per pair (times are their
    median) and the time limit per pair (checked between repeats: the runs are in this
    process, so a hang is not stopped).
out: a directory for the study's reports (results.json, summary.md, profiles), as
    `suspopt bench --out` writes them; '': none.
A callback's exception is raised again when the grid is done.)");

  m.def(
      "solver_names", [] { return SolverNames(); },
      "The names suspopt.solve takes, in the registry's order.");
}

}  // namespace suspopt::python
