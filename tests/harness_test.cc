#include "benchmarks/harness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "benchmarks/suite.h"
#include "solvers/solver_registry.h"
#include "test_problems.h"

namespace suspopt::bench {
namespace {

// A solver whose solve crashes, hangs or throws, to show that the harness survives each (an
// exception the protocol already turns into a failed solve).
class MisbehavingSolver final : public Solver {
 public:
  enum class Mode { kCrash, kHang, kThrow };
  explicit MisbehavingSolver(Mode mode) : mode_(mode) {}
  std::string name() const override {
    return mode_ == Mode::kCrash ? "crasher" : (mode_ == Mode::kHang ? "hanger" : "thrower");
  }
  std::string Unsupported(const Problem&) const override { return {}; }
  bool handles_constraints() const override { return true; }
  nlohmann::json options() const override { return nlohmann::json::object(); }

 private:
  void Minimize(const CountingProblem&, const SolveLimits&, SolverSummary*) const override {
    switch (mode_) {
      case Mode::kCrash:
        std::abort();  // as MUMPS does when two Ipopt solves run at once
      case Mode::kHang:
        while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
      case Mode::kThrow:
        throw std::runtime_error("solver exploded");
    }
  }

  Mode mode_;
};

BenchCase RosenbrockCase() {
  auto problem = std::make_shared<testing::RosenbrockProblem>();
  BenchCase c;
  c.suite = "test";
  c.problem = "rosenbrock";
  c.start = "standard";
  c.unsupported = [problem](const Solver& s) { return s.Unsupported(*problem); };
  c.run = [problem](const Solver& solver, const SolveLimits& limits, RunRecord& record) {
    const SolverSummary s = solver.Solve(*problem, limits);
    record.status = ToString(s.status);
    record.message = s.message;
    record.cost = s.final_cost;
    record.iterations = s.iterations;
    record.solved = s.converged() && s.final_cost < 1e-12;
  };
  return c;
}

TEST(HarnessTest, CrashesHangsAndExceptionsAreFailedRunsAndTheGridGoesOn) {
  const MisbehavingSolver crasher(MisbehavingSolver::Mode::kCrash);
  const MisbehavingSolver hanger(MisbehavingSolver::Mode::kHang);
  const MisbehavingSolver thrower(MisbehavingSolver::Mode::kThrow);
  const auto ceres = MakeSolver("ceres");
  HarnessOptions options;
  options.time_limit_s = 1.0;
  options.repeat = 3;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<RunRecord> runs =
      RunGrid({RosenbrockCase()}, {&crasher, &hanger, &thrower, ceres.get()}, options, nullptr);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].status, "crashed");
  EXPECT_NE(runs[0].message.find("signal 6"), std::string::npos) << runs[0].message;
  EXPECT_EQ(runs[1].status, "timeout");
  // The solve protocol turns the exception into a failed solve; the run itself did not fail.
  EXPECT_EQ(runs[2].status, "failed");
  EXPECT_NE(runs[2].message.find("exception inside thrower: solver exploded"), std::string::npos)
      << runs[2].message;
  EXPECT_FALSE(runs[2].run_failed());
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(runs[static_cast<std::size_t>(i)].run_failed());
  EXPECT_EQ(runs[3].status, "converged");
  EXPECT_TRUE(runs[3].solved);
  EXPECT_FALSE(runs[3].run_failed());
  EXPECT_LE(runs[3].time_min_s, runs[3].time_median_s);
  EXPECT_LE(runs[3].time_median_s, runs[3].time_max_s);
  EXPECT_LT(elapsed, 5.0);  // the hang was cut at its 1 s limit
}

// Isolated and in-process runs give the same record; the isolated one also its process overhead
// (the fork and the record's way back: more than nothing), the in-process one none. Every repeat's
// time is kept, ascending, between min and max.
TEST(HarnessTest, InProcessRunsGiveTheSameRecordWithoutOverhead) {
  const auto ceres = MakeSolver("ceres");
  HarnessOptions options;
  options.repeat = 3;
  const RunRecord isolated = RunGrid({RosenbrockCase()}, {ceres.get()}, options, nullptr).at(0);
  options.isolate = false;
  const RunRecord in_process = RunGrid({RosenbrockCase()}, {ceres.get()}, options, nullptr).at(0);
  for (const RunRecord* r : {&isolated, &in_process}) {
    EXPECT_EQ(r->status, "converged");
    EXPECT_TRUE(r->solved);
    ASSERT_EQ(r->time_samples_s.size(), 3u);
    EXPECT_TRUE(std::is_sorted(r->time_samples_s.begin(), r->time_samples_s.end()));
    EXPECT_EQ(r->time_samples_s.front(), r->time_min_s);
    EXPECT_EQ(r->time_samples_s[1], r->time_median_s);
    EXPECT_EQ(r->time_samples_s.back(), r->time_max_s);
  }
  EXPECT_EQ(in_process.cost, isolated.cost);
  EXPECT_EQ(in_process.iterations, isolated.iterations);
  EXPECT_GT(isolated.overhead_s, 0.0);
  EXPECT_TRUE(std::isnan(in_process.overhead_s));
}

TEST(HarnessTest, UnsupportedPairsAreRecordedWithoutRunning) {
  const auto lls = MakeSolver("lls");
  const std::vector<RunRecord> runs = RunGrid({RosenbrockCase()}, {lls.get()}, {}, nullptr);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "unsupported");
  EXPECT_FALSE(runs[0].run_failed());
  EXPECT_NE(runs[0].message.find("linear least-squares form"), std::string::npos);
}

// The bar for NIST: Ceres LM solves at least 53 of the 54 runs with mean LRE ≥ 9; the
// portfolio ceres+nlopt-bobyqa solves all 54.
TEST(HarnessTest, NistSuiteWithCeresAndThePortfolio) {
  const std::vector<BenchCase> cases =
      MakeSuite("nist", {std::string(SUSPOPT_DATA_DIR) + "/nist", ""});
  ASSERT_EQ(cases.size(), 54u);
  const auto ceres = MakeSolver("ceres");
  const auto portfolio = MakeSolver("ceres+nlopt-bobyqa");
  const std::vector<RunRecord> runs = RunGrid(cases, {ceres.get(), portfolio.get()}, {}, nullptr);
  int solved_ceres = 0, solved_portfolio = 0;
  double lre_sum = 0.0;
  for (const RunRecord& r : runs) {
    ASSERT_FALSE(r.run_failed()) << r.problem << " " << r.message;
    if (r.solver == "ceres") {
      solved_ceres += r.solved;
      lre_sum += r.quality["lre"].get<double>();
      if (!r.solved) {
        EXPECT_EQ(r.problem + "/" + r.start, "BoxBOD/1");
      }
    } else {
      solved_portfolio += r.solved;
    }
  }
  EXPECT_GE(solved_ceres, 53);
  EXPECT_GE(lre_sum / 54.0, 9.0);
  EXPECT_EQ(solved_portfolio, 54);
}

}  // namespace
}  // namespace suspopt::bench
