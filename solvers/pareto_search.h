// A Pareto front of any multi-objective problem (Problem::objective_count() > 1; the whole
// mechanism's is DesignObjectives): NSGA-II (pagmo) inside the problem's bounds, with the
// objectives evaluated in parallel batches, then, for a problem that offers scalarised solves,
// every front design polished by a gradient-based weighted-sum solve, the single-objective optima
// added as anchors (each followed by an ε-constraint solve for the other objectives), and the
// non-dominated designs of all of them kept.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/opt/problem.h"
#include "core/opt/solver.h"

namespace suspopt {

struct ParetoOptions {
  int population = 64;  // NSGA-II needs a multiple of 4, at least 8
  int generations = 100;
  std::uint64_t seed = 1;
  // For the batch evaluations and the polish; 1 whatever this says for a problem whose
  // thread_safety() is not kConstant.
  int threads = 1;
  // Solver of the polish and the anchors (immutable, safe to run on several threads: Ceres or
  // NLopt); nullptr: no polish and no anchors, the NSGA-II front alone.
  const Solver* polisher = nullptr;
  // Solver of the anchors' ε-constraint step (it must take constraints and be as safe on threads:
  // NLopt SLSQP); nullptr: a weighted-sum polish instead.
  const Solver* constrained_polisher = nullptr;
  // How much of its single-objective optimum an anchor may give up for the other objectives (in
  // the objective's unit: RMS tolerances for the mechanism's).
  double anchor_slack = 0.005;
  // Called after every generation with (generation, generations); may be empty.
  std::function<void(int, int)> progress = {};
};

// Where a design of the front comes from.
enum class DesignOrigin {
  kInitial,   // the mechanism as given
  kEvolved,   // NSGA-II's last population
  kPolished,  // a weighted-sum solve from an evolved design
  kAnchor,    // a single-criterion solve (from the design and from the best evolved design)
};
std::string_view ToString(DesignOrigin origin);  // "initial", "evolved", "polished", "anchor"

struct ParetoDesign {
  Eigen::VectorXd parameters;
  std::vector<double> objectives;
  DesignOrigin origin = DesignOrigin::kEvolved;
};

struct ParetoResult {
  // The non-dominated designs that assemble, without duplicates (objectives equal to 1e-12
  // relative), sorted by their first objective.
  std::vector<ParetoDesign> front;
  std::vector<double> initial_objectives;  // kInfeasibleObjective where the start fails
  // NSGA-II's batch evaluations (pagmo's count) and the wall time they took.
  long long evaluations = 0;
  long long unassembled_evaluations = 0;
  double evaluation_seconds = 0.0;
  double evolution_seconds = 0.0;  // the whole NSGA-II run, evaluations included
  // The polish and anchor solves: how many, the calls they made to their problems (residuals,
  // Jacobians, objectives, gradients, constraints: one each), their wall time.
  int polish_solves = 0;
  long long polish_calls = 0;
  double polish_seconds = 0.0;
  int front_from_polish = 0;  // front designs that are polished or anchors
};

// Why `options` are not usable for `problem`: `option` names the ParetoOptions member at fault
// ("population", "generations", "threads"; empty when the problem is: no finite bounds, no
// scalarised solves for a polisher), `reason` says what is wrong.
struct ParetoOptionsRefusal {
  std::string option;
  std::string reason;
};

// Unset when `options` are usable for `problem`; else why not: options out of range
// (population not a multiple of 4, below 8 or above 100000, generations < 0, threads < 1), a
// problem without finite bounds, a polisher for a problem that offers no scalarised solves, or a
// population whose ParetoMemoryEstimate exceeds MemoryLimitBytes() (with the largest that fits).
std::optional<ParetoOptionsRefusal> RefuseParetoOptions(const Problem& problem,
                                                        const ParetoOptions& options);
// RefuseParetoOptions' reason, or empty.
std::string ParetoOptionsProblem(const Problem& problem, const ParetoOptions& options);

// Throws InputError where ParetoOptionsProblem gives a reason (before anything runs), and where
// pagmo refuses the problem. A design is feasible where problem.Objectives returns true; its
// values must then lie below kInfeasibleObjective.
ParetoResult ParetoSearch(const Problem& problem, const ParetoOptions& options);

// The objectives of `count` designs (`designs`: count × parameter_count values, design after
// design) into `values` (count × objective_count; kInfeasibleObjective for a design outside the
// domain), on up to `threads` threads (1 unless the problem's thread_safety() is kConstant);
// returns how many designs were outside the domain. The batch evaluation of the search, exposed
// for its benchmark.
long long EvaluateDesigns(const Problem& problem, const double* designs, std::size_t count,
                          double* values, int threads);

// An upper bound on the bytes a search of `population` designs needs: pagmo's NSGA-II keeps
// every dominance pair of each generation's 2 × population designs (up to 16 P² bytes), which
// dominates for populations of more than a few hundred.
std::size_t ParetoMemoryEstimate(int population, int parameters, int objectives);

// The reference point of a front's hypervolume: `given` when it is not empty; else the initial
// design's objectives where it is feasible; else the front's worst value in each objective plus
// 10 %. `kind` says which: "given", "initial design" or "front's nadir + 10 %".
struct HypervolumeReference {
  std::vector<double> point;
  std::string kind;
};
HypervolumeReference ReferenceFor(const ParetoResult& result, const std::vector<double>& given);

// a dominates b: no objective worse, one better.
bool Dominates(const std::vector<double>& a, const std::vector<double>& b);

// The indices of the points no other point dominates, in their order (memory linear in the
// number of points).
std::vector<std::size_t> NonDominated(const std::vector<std::vector<double>>& points);

// The hypervolume (pagmo's) the points dominate up to `reference`, counting only the points
// below the reference in every objective; 0 when none is. `counted` (optional) receives how many.
double Hypervolume(const std::vector<std::vector<double>>& points,
                   const std::vector<double>& reference, int* counted = nullptr);

}  // namespace suspopt
