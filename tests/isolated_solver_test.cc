#include "solvers/internal/isolated_solver.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "solvers/ceres_solver.h"
#include "solvers/ipopt_solver.h"
#include "test_problems.h"

namespace suspopt {
namespace {

class AbortingSolver final : public Solver {
 public:
  std::string name() const override { return "aborter"; }
  std::string Unsupported(const Problem&) const override { return {}; }
  bool handles_constraints() const override { return false; }

 private:
  void Minimize(const CountingProblem&, const SolveLimits&, SolverSummary*) const override {
    std::abort();
  }
  nlohmann::json options() const override { return nlohmann::json::object(); }
};

TEST(IsolatedSolverTest, ACrashIsAFailedSolve) {
  const IsolatedSolver isolated(std::make_unique<AbortingSolver>());
  const SolverSummary s = isolated.Solve(testing::RosenbrockProblem());
  EXPECT_EQ(s.status, SolverStatus::kFailed);
  EXPECT_NE(s.message.find("crashed: signal 6"), std::string::npos) << s.message;
  EXPECT_EQ(s.solver, "aborter");
}

TEST(IsolatedSolverTest, GivesTheSameRecordAsTheSolverItself) {
  const IsolatedSolver isolated(std::make_unique<IpoptSolver>());
  const SolverSummary direct = IpoptSolver().Solve(testing::Hs071Problem());
  const SolverSummary s = isolated.Solve(testing::Hs071Problem());
  EXPECT_EQ(s.status, direct.status);
  EXPECT_EQ(s.iterations, direct.iterations);
  EXPECT_EQ(s.evaluations.function_evaluations(), direct.evaluations.function_evaluations());
  EXPECT_EQ(s.final_cost, direct.final_cost);  // bit for bit: the JSON keeps 17 digits
  EXPECT_EQ(s.parameters, direct.parameters);
  EXPECT_TRUE(isolated.options()["isolated_process"].get<bool>());
}

TEST(IsolatedSolverTest, UnsupportedProblemsAreDeclinedWithoutForking) {
  const IsolatedSolver isolated(std::make_unique<CeresSolver>());
  EXPECT_EQ(isolated.Solve(testing::Hs071Problem()).status, SolverStatus::kUnsupported);
}

}  // namespace
}  // namespace suspopt
