#include "solvers/pareto_search.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <thread>

#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/common/names.h"
#include "core/io/internal/memory_limit.h"
#include "core/opt/scalarised_solves.h"

namespace suspopt {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// body(i) for i in [0, count) on up to `threads` threads, each taking the next index; the first
// exception any call throws is rethrown here once all have stopped.
void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
  const std::size_t workers = std::min(static_cast<std::size_t>(std::max(threads, 1)), count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// Up to `threads` when the problem may be evaluated from several threads at once, else 1.
int ThreadsFor(const Problem& problem, int threads) {
  return problem.thread_safety() == ThreadSafety::kConstant ? threads : 1;
}

// The objectives at x; kInfeasibleObjective everywhere outside the domain.
std::vector<double> ObjectivesAt(const Problem& problem, const double* x) {
  std::vector<double> f(static_cast<std::size_t>(problem.objective_count()));
  if (!problem.Objectives(x, f.data())) std::fill(f.begin(), f.end(), kInfeasibleObjective);
  return f;
}

// The problem as a pagmo user-defined problem, as thread-safe as it declares.
struct ObjectivesUdp {
  const Problem* problem = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return ObjectivesAt(*problem, x.data());
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Eigen::VectorXd lower = problem->lower_bounds();
    const Eigen::VectorXd upper = problem->upper_bounds();
    return {pagmo::vector_double(lower.data(), lower.data() + lower.size()),
            pagmo::vector_double(upper.data(), upper.data() + upper.size())};
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(problem->objective_count());
  }
  pagmo::thread_safety get_thread_safety() const {
    return problem->thread_safety() == ThreadSafety::kConstant ? pagmo::thread_safety::constant
                                                               : pagmo::thread_safety::none;
  }
  std::string get_name() const { return "suspopt " + problem->name(); }
};

struct EvaluationStats {
  std::atomic<long long> unassembled{0};
  std::atomic<long long> nanoseconds{0};
};

// A pagmo user-defined batch evaluator: the batch split over `threads` std::threads (pagmo's own
// thread_bfe uses TBB's pool, whose size this process would have to set globally).
struct ParallelEvaluator {
  int threads = 1;
  std::shared_ptr<EvaluationStats> stats;

  pagmo::vector_double operator()(const pagmo::problem& problem,
                                  const pagmo::vector_double& batch) const {
    const ObjectivesUdp* udp = problem.extract<ObjectivesUdp>();
    if (udp == nullptr) throw std::logic_error("ParallelEvaluator: not a suspopt problem");
    const std::size_t nx = problem.get_nx();
    const std::size_t nf = problem.get_nf();
    const std::size_t count = batch.size() / nx;
    pagmo::vector_double fitness(count * nf);
    const Clock::time_point start = Clock::now();
    const long long unassembled =
        EvaluateDesigns(*udp->problem, batch.data(), count, fitness.data(), threads);
    stats->unassembled += unassembled;
    stats->nanoseconds +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
    return fitness;
  }
  std::string get_name() const { return "suspopt parallel evaluator"; }
};

bool Assembles(const std::vector<double>& objectives) {
  return !objectives.empty() && objectives[0] < kInfeasibleObjective;
}

// One polish task, from `start`:
// - kWeighted: towards the weighted sum of every objective, each weighed by the inverse of its
//   value at the start (so that the solve improves the objectives in proportion rather than
//   sliding along the front);
// - kEqualWeights: towards the problem's own weighting, the front's balanced compromise (for the
//   mechanism: `optimize`'s objective), by each polisher;
// - an anchor (single = an objective's index): that objective alone by each polisher, then, from
//   the better result, the others with it held near its optimum (an ε-constraint).
struct PolishTask {
  static constexpr int kWeighted = -1;
  static constexpr int kEqualWeights = -2;
  Eigen::VectorXd start;
  int single = kWeighted;
};

// What one task found, with the solves it ran and the calls they made to their problems.
struct PolishOutcome {
  std::vector<ParetoDesign> designs;
  ScalarisedTally tally;
};

// Runs polish tasks through the problem's scalarised solves; const and sharing nothing between
// calls, so tasks run on several threads.
class Polish {
 public:
  Polish(const Problem& problem, const ParetoOptions& options)
      : problem_(problem), solves_(*problem.scalarised_solves()), options_(options) {}

  PolishOutcome Run(const PolishTask& task) const {
    PolishOutcome outcome;
    if (task.single == PolishTask::kEqualWeights) {
      // By each polisher: from other starts they can end in other local optima (on the paper's
      // case from the design both reach cost 326.068).
      for (const Solver* solver : Polishers()) {
        if (auto d = SolveFrom(task.start, {.kind = Scalarisation::Kind::kOwnWeights}, *solver,
                               &outcome)) {
          outcome.designs.push_back(std::move(*d));
        }
      }
      return outcome;
    }
    Eigen::VectorXd start = task.start;
    std::vector<double> start_objectives = ObjectivesAt(problem_, start.data());
    if (task.single >= 0) {
      // The single-objective optimum by each polisher (they stop at different points of an
      // objective's often degenerate optimum); the better one goes on to the ε-constraint step.
      const std::size_t c = static_cast<std::size_t>(task.single);
      std::optional<ParetoDesign> best;
      for (const Solver* solver : Polishers()) {
        std::optional<ParetoDesign> anchor =
            SolveFrom(start, {.kind = Scalarisation::Kind::kSingle, .objective = task.single},
                      *solver, &outcome);
        if (!anchor) continue;
        anchor->origin = DesignOrigin::kAnchor;
        if (!best || anchor->objectives[c] < best->objectives[c]) best = anchor;
        outcome.designs.push_back(std::move(*anchor));
      }
      if (!best) return outcome;
      start = best->parameters;
      start_objectives = best->objectives;
    }
    if (!Assembles(start_objectives)) return outcome;
    if (task.single >= 0 && options_.constrained_polisher != nullptr) {
      if (auto d = SolveFrom(start,
                             {.kind = Scalarisation::Kind::kEpsilonConstraint,
                              .weights = Weights(start_objectives),
                              .objective = task.single,
                              .slack = options_.anchor_slack},
                             *options_.constrained_polisher, &outcome)) {
        d->origin = DesignOrigin::kAnchor;
        outcome.designs.push_back(std::move(*d));
      }
    } else if (auto d = SolveFrom(
                   start,
                   {.kind = Scalarisation::Kind::kWeighted, .weights = Weights(start_objectives)},
                   *options_.polisher, &outcome)) {
      outcome.designs.push_back(std::move(*d));
    }
    return outcome;
  }

 private:
  std::vector<const Solver*> Polishers() const {
    std::vector<const Solver*> solvers = {options_.polisher};
    if (options_.constrained_polisher != nullptr) solvers.push_back(options_.constrained_polisher);
    return solvers;
  }

  // Each objective weighed by the inverse of its value in f, in its scale (down to 1e-3).
  std::vector<double> Weights(const std::vector<double>& f) const {
    std::vector<double> weights(f.size());
    for (std::size_t c = 0; c < f.size(); ++c) {
      weights[c] = 1.0 / std::max(f[c] / solves_.objective_scale(static_cast<int>(c)), 1e-3);
    }
    return weights;
  }

  // The design a scalarised solve from x0 reaches, when it returns one inside the domain.
  std::optional<ParetoDesign> SolveFrom(const Eigen::VectorXd& x0,
                                        const Scalarisation& scalarisation, const Solver& solver,
                                        PolishOutcome* outcome) const {
    const std::optional<Eigen::VectorXd> x =
        solves_.SolveScalarised(scalarisation, x0, solver, &outcome->tally);
    if (!x) return std::nullopt;
    std::vector<double> f = ObjectivesAt(problem_, x->data());
    if (!Assembles(f)) return std::nullopt;
    return ParetoDesign{*x, std::move(f), DesignOrigin::kPolished};
  }

  const Problem& problem_;
  const ScalarisedSolves& solves_;
  const ParetoOptions& options_;
};

// The polish tasks: every design of the evolved front (weighted); the compromise from the design
// and from the evolved design with the least sum of squares; for each criterion, an anchor from
// the design and from the evolved design best in it (the front's ends).
std::vector<PolishTask> PolishTasks(const Eigen::VectorXd& design,
                                    const std::vector<ParetoDesign>& evolved,
                                    const std::vector<std::size_t>& evolved_front,
                                    std::size_t objective_count) {
  std::vector<PolishTask> tasks;
  for (std::size_t i : evolved_front) tasks.push_back({evolved[i].parameters});
  const auto best_by = [&](const auto& key) {
    return std::min_element(
               evolved.begin(), evolved.end(),
               [&](const ParetoDesign& a, const ParetoDesign& b) { return key(a) < key(b); })
        ->parameters;
  };
  tasks.push_back({design, PolishTask::kEqualWeights});
  if (!evolved.empty()) {
    tasks.push_back({best_by([](const ParetoDesign& d) {
                       double sum = 0.0;
                       for (double f : d.objectives) sum += f * f;
                       return sum;
                     }),
                     PolishTask::kEqualWeights});
  }
  for (std::size_t c = 0; c < objective_count; ++c) {
    tasks.push_back({design, static_cast<int>(c)});
    if (!evolved.empty()) {
      tasks.push_back(
          {best_by([c](const ParetoDesign& d) { return d.objectives[c]; }), static_cast<int>(c)});
    }
  }
  return tasks;
}

}  // namespace

std::string_view ToString(DesignOrigin origin) {
  switch (origin) {
    case DesignOrigin::kInitial:
      return "initial";
    case DesignOrigin::kEvolved:
      return "evolved";
    case DesignOrigin::kPolished:
      return "polished";
    case DesignOrigin::kAnchor:
      return "anchor";
  }
  return "evolved";
}

long long EvaluateDesigns(const Problem& problem, const double* designs, std::size_t count,
                          double* values, int threads) {
  const std::size_t nx = static_cast<std::size_t>(problem.parameter_count());
  const std::size_t nf = static_cast<std::size_t>(problem.objective_count());
  std::atomic<long long> unassembled{0};
  ParallelFor(count, ThreadsFor(problem, threads), [&](std::size_t i) {
    if (!problem.Objectives(designs + i * nx, values + i * nf)) {
      std::fill(values + i * nf, values + (i + 1) * nf, kInfeasibleObjective);
      ++unassembled;
    }
  });
  return unassembled.load();
}

bool Dominates(const std::vector<double>& a, const std::vector<double>& b) {
  return pagmo::pareto_dominance(a, b);
}

std::vector<std::size_t> NonDominated(const std::vector<std::vector<double>>& points) {
  // One pass against the front found so far: memory in the number of points, not its square
  // (pagmo's fast_non_dominated_sorting keeps every dominance pair).
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (const std::size_t f : front) {
      if (pagmo::pareto_dominance(points[f], points[i])) {
        dominated = true;
        break;
      }
    }
    if (dominated) continue;
    std::erase_if(front,
                  [&](std::size_t f) { return pagmo::pareto_dominance(points[i], points[f]); });
    front.push_back(i);
  }
  std::sort(front.begin(), front.end());
  return front;
}

std::size_t ParetoMemoryEstimate(int population, int parameters, int objectives) {
  const std::size_t p = static_cast<std::size_t>(std::max(population, 0));
  const std::size_t per_design =
      sizeof(double) * static_cast<std::size_t>(std::max(parameters, 0) + std::max(objectives, 0));
  // pagmo's NSGA-II sorts parents and offspring together (2P designs) in every generation: each
  // of their (2P)²/2 pairs may be a dominance, an 8-byte index; the designs live a few times over.
  return 16 * p * p + 8 * p * per_design;
}

double Hypervolume(const std::vector<std::vector<double>>& points,
                   const std::vector<double>& reference, int* counted) {
  std::vector<pagmo::vector_double> inside;
  for (const std::vector<double>& p : points) {
    bool below = p.size() == reference.size();
    for (std::size_t k = 0; below && k < p.size(); ++k) below = p[k] < reference[k];
    if (below) inside.push_back(p);
  }
  if (counted != nullptr) *counted = static_cast<int>(inside.size());
  if (inside.empty()) return 0.0;
  return pagmo::hypervolume(inside, true).compute(reference);
}

std::optional<ParetoOptionsRefusal> RefuseParetoOptions(const Problem& objectives,
                                                        const ParetoOptions& options) {
  const auto refuse = [](std::string option, std::string reason) {
    return std::optional(ParetoOptionsRefusal{std::move(option), std::move(reason)});
  };
  if (options.population < 8 || options.population % 4 != 0 || options.population > 100000) {
    return refuse("population", "NSGA-II population: a multiple of 4 from 8 to 100000, got " +
                                    std::to_string(options.population));
  }
  if (options.generations < 0 || options.generations > 1000000) {
    return refuse("generations",
                  "NSGA-II generations: 0 to 1000000, got " + std::to_string(options.generations));
  }
  if (options.threads < 1 || options.threads > 1024) {
    return refuse("threads", "threads: 1 to 1024, got " + std::to_string(options.threads));
  }
  if (!objectives.lower_bounds().allFinite() || !objectives.upper_bounds().allFinite()) {
    return refuse("", Quoted(objectives.name()) +
                          " has an unbounded parameter; NSGA-II samples its designs inside "
                          "finite bounds");
  }
  if (options.polisher != nullptr && objectives.scalarised_solves() == nullptr) {
    return refuse("", Quoted(objectives.name()) + " offers no scalarised solves for the polish");
  }
  const std::size_t need = ParetoMemoryEstimate(options.population, objectives.parameter_count(),
                                                objectives.objective_count());
  if (const std::size_t limit = MemoryLimitBytes(); need > limit) {
    std::size_t fits = 8;
    while (ParetoMemoryEstimate(static_cast<int>(fits + 4), objectives.parameter_count(),
                                objectives.objective_count()) <= limit) {
      fits += 4;
    }
    return refuse("population", "NSGA-II population " + std::to_string(options.population) +
                                    " may need " + FormatBytes(need) +
                                    " (pagmo's non-dominated sorting keeps up to 16 P^2 bytes), "
                                    "more than the " +
                                    FormatBytes(limit) + " this process may use; at most " +
                                    std::to_string(fits) + " fit");
  }
  return std::nullopt;
}

std::string ParetoOptionsProblem(const Problem& objectives, const ParetoOptions& options) {
  const std::optional<ParetoOptionsRefusal> refusal = RefuseParetoOptions(objectives, options);
  return refusal ? refusal->reason : std::string();
}

namespace {

// NSGA-II from `design` (one of the first generation when it assembles), one generation per call
// so that progress can be reported; the algorithm's random stream continues from call to call, so
// the run is the same as one call of G generations. Returns the last population's assembled
// designs; fills `result`'s evaluation counts and times.
std::vector<ParetoDesign> Evolve(const Problem& objectives, const ParetoOptions& options,
                                 const Eigen::VectorXd& design, ParetoResult* result) {
  const std::size_t nx = static_cast<std::size_t>(objectives.parameter_count());
  const Clock::time_point evolution_start = Clock::now();
  const auto stats = std::make_shared<EvaluationStats>();
  std::vector<ParetoDesign> evolved;
  if (nx > 0) {
    pagmo::problem problem{ObjectivesUdp{&objectives}};
    const pagmo::bfe evaluator{ParallelEvaluator{ThreadsFor(objectives, options.threads), stats}};
    pagmo::population population(problem, evaluator,
                                 static_cast<pagmo::population::size_type>(options.population),
                                 static_cast<unsigned>(options.seed));
    if (Assembles(result->initial_objectives)) {
      population.set_xf(0, pagmo::vector_double(design.data(), design.data() + design.size()),
                        result->initial_objectives);
    }
    pagmo::nsga2 algorithm(1, 0.95, 10.0, 1.0 / static_cast<double>(nx), 50.0,
                           static_cast<unsigned>(options.seed));
    algorithm.set_bfe(evaluator);
    for (int g = 0; g < options.generations && !InterruptRequested(); ++g) {
      population = algorithm.evolve(population);
      if (options.progress) options.progress(g + 1, options.generations);
    }
    result->evaluations = static_cast<long long>(population.get_problem().get_fevals());
    for (std::size_t i = 0; i < population.size(); ++i) {
      const pagmo::vector_double& f = population.get_f()[i];
      if (!Assembles(f)) continue;
      const pagmo::vector_double& x = population.get_x()[i];
      evolved.push_back({Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(nx)),
                         f, DesignOrigin::kEvolved});
    }
  }
  result->evolution_seconds = SecondsSince(evolution_start);
  result->evaluation_seconds = 1e-9 * static_cast<double>(stats->nanoseconds.load());
  result->unassembled_evaluations = stats->unassembled.load();
  return evolved;
}

// The polish (PolishTasks) of the evolved front, on every thread; each task's designs join
// `candidates`, its counts and time `result`.
void PolishFront(const Problem& objectives, const ParetoOptions& options,
                 const Eigen::VectorXd& design, const std::vector<ParetoDesign>& evolved,
                 const std::vector<std::size_t>& evolved_front,
                 std::vector<ParetoDesign>* candidates, ParetoResult* result) {
  const std::vector<PolishTask> tasks = PolishTasks(
      design, evolved, evolved_front, static_cast<std::size_t>(objectives.objective_count()));
  const Polish polish(objectives, options);
  std::vector<PolishOutcome> outcomes(tasks.size());
  const Clock::time_point polish_start = Clock::now();
  ParallelFor(tasks.size(), ThreadsFor(objectives, options.threads),
              [&](std::size_t k) { outcomes[k] = polish.Run(tasks[k]); });
  result->polish_seconds = SecondsSince(polish_start);
  for (PolishOutcome& outcome : outcomes) {
    result->polish_solves += outcome.tally.solves;
    result->polish_calls += outcome.tally.calls;
    for (ParetoDesign& d : outcome.designs) candidates->push_back(std::move(d));
  }
}

// The non-dominated designs of `candidates`, one of each objective vector (equal to 1e-12
// relative), in ascending order of their objectives.
std::vector<ParetoDesign> FrontOf(const std::vector<ParetoDesign>& candidates) {
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : candidates) points.push_back(d.objectives);
  std::vector<ParetoDesign> front;
  for (std::size_t i : NonDominated(points)) front.push_back(candidates[i]);
  std::stable_sort(front.begin(), front.end(), [](const ParetoDesign& a, const ParetoDesign& b) {
    return a.objectives < b.objectives;
  });
  const auto same = [](const ParetoDesign& a, const ParetoDesign& b) {
    for (std::size_t k = 0; k < a.objectives.size(); ++k) {
      const double scale = std::max({std::abs(a.objectives[k]), std::abs(b.objectives[k]), 1e-300});
      if (std::abs(a.objectives[k] - b.objectives[k]) > 1e-12 * scale) return false;
    }
    return true;
  };
  front.erase(std::unique(front.begin(), front.end(), same), front.end());
  return front;
}

}  // namespace

ParetoResult ParetoSearch(const Problem& objectives, const ParetoOptions& options) {
  if (const std::string problem = ParetoOptionsProblem(objectives, options); !problem.empty()) {
    throw InputError(problem);
  }
  ParetoResult result;
  const Eigen::VectorXd design = objectives.start();
  result.initial_objectives = ObjectivesAt(objectives, design.data());
  std::vector<ParetoDesign> candidates;
  if (Assembles(result.initial_objectives)) {
    candidates.push_back({design, result.initial_objectives, DesignOrigin::kInitial});
  }
  const std::vector<ParetoDesign> evolved = Evolve(objectives, options, design, &result);
  std::vector<std::vector<double>> evolved_objectives;
  for (const ParetoDesign& d : evolved) evolved_objectives.push_back(d.objectives);
  const std::vector<std::size_t> evolved_front = NonDominated(evolved_objectives);
  if (options.polisher != nullptr && !InterruptRequested()) {
    PolishFront(objectives, options, design, evolved, evolved_front, &candidates, &result);
  }
  for (std::size_t i : evolved_front) candidates.push_back(evolved[i]);
  result.front = FrontOf(candidates);
  for (const ParetoDesign& d : result.front) {
    if (d.origin == DesignOrigin::kPolished || d.origin == DesignOrigin::kAnchor) {
      ++result.front_from_polish;
    }
  }
  return result;
}

HypervolumeReference ReferenceFor(const ParetoResult& result, const std::vector<double>& given) {
  if (!given.empty()) return {.point = given, .kind = "given"};
  if (!result.initial_objectives.empty() && result.initial_objectives[0] < kInfeasibleObjective) {
    return {.point = result.initial_objectives, .kind = "initial design"};
  }
  std::vector<double> nadir(result.front.empty() ? 0 : result.front[0].objectives.size(), 0.0);
  for (const ParetoDesign& d : result.front) {
    for (std::size_t k = 0; k < nadir.size(); ++k) nadir[k] = std::max(nadir[k], d.objectives[k]);
  }
  for (double& r : nadir) r *= 1.1;
  return {.point = std::move(nadir), .kind = "front's nadir + 10 %"};
}

}  // namespace suspopt
