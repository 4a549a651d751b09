#include "benchmarks/suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "benchmarks/bench_report.h"
#include "benchmarks/harness.h"
#include "core/common/error.h"
#include "core/opt/autodiff_problem.h"
#include "solvers/solver_registry.h"

namespace suspopt::bench {
namespace {

// A user's problem, written once for doubles and Jets: the circle through three points, as least
// squares over its centre and radius; at (0, 0), r = 1 every residual is 0.
struct CircleFit {
  static constexpr int kParameters = 3;
  static constexpr int kResiduals = 3;
  template <class T>
  bool operator()(const T* p, T* r) const {
    const double points[3][2] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
    using std::sqrt;
    for (int k = 0; k < 3; ++k) {
      const T dx = points[k][0] - p[0], dy = points[k][1] - p[1];
      r[k] = sqrt(dx * dx + dy * dy) - p[2];
    }
    return true;
  }
};

// A suite of the user's own, with a quality of its own, registered once.
void RegisterCircleSuite() {
  static const bool registered = [] {
    SuiteRegistry::Global().Add(
        {.name = "circle",
         .description = "a circle through three points, from two starts",
         .quality = {{.key = "radius_error",
                      .factor = 10.0,
                      .floor = 1e-9,
                      .label = "max |r - 1|",
                      .format = "%.1e"}},
         .make = [](const SuiteData&) {
           std::vector<BenchCase> cases;
           for (const double offset : {0.3, 3.0}) {
             auto problem = std::make_shared<AutoDiffProblem<CircleFit>>(
                 "circle", Eigen::Vector3d(offset, offset, 0.5));
             cases.push_back(CaseFromProblem(
                 problem, "circle", "offset_" + std::to_string(offset),
                 [](const SolverSummary& s) {
                   return nlohmann::json{{"radius_error", std::abs(s.parameters[2] - 1.0)}};
                 },
                 [](const SolverSummary& s) { return std::abs(s.parameters[2] - 1.0) < 1e-6; }));
           }
           return cases;
         }});
    return true;
  }();
  (void)registered;
}

TEST(SuiteTest, AUsersSuiteRunsThroughTheHarnessAndItsReports) {
  RegisterCircleSuite();
  const std::vector<BenchCase> cases = MakeSuite("circle", {});
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].variables, 3);
  EXPECT_EQ(cases[0].residuals, 3);
  const std::unique_ptr<Solver> ceres = MakeSolver("ceres");
  const std::unique_ptr<Solver> lls = MakeSolver("lls");
  const std::vector<RunRecord> runs = RunGrid(cases, {ceres.get(), lls.get()}, {}, nullptr);
  ASSERT_EQ(runs.size(), 4u);
  int solved = 0;
  for (const RunRecord& r : runs) {
    if (r.solver == "lls") {
      EXPECT_EQ(r.status, "unsupported");  // no linear least-squares form
    } else {
      EXPECT_EQ(r.status, "converged") << r.message;
      EXPECT_LT(r.quality["radius_error"].get<double>(), 1e-8);
      solved += r.solved;
    }
  }
  EXPECT_EQ(solved, 2);
  // The summary reads the suite's schema: its label, the worst of the runs.
  const std::string summary = SummaryTable(runs).Aligned();
  EXPECT_NE(summary.find("max |r - 1| "), std::string::npos) << summary;
}

TEST(SuiteTest, CompareReadsTheSuitesSchema) {
  RegisterCircleSuite();
  RunRecord before;
  before.suite = "circle";
  before.problem = "circle";
  before.solver = "ceres";
  before.quality = {{"radius_error", 1e-12}};
  RunRecord after = before;
  std::string detail;
  after.quality = {{"radius_error", 5e-10}};  // within the floor of 1e-9: noise
  EXPECT_EQ(CompareQuality(before, after, &detail), 0);
  after.quality = {{"radius_error", 2e-6}};
  EXPECT_EQ(CompareQuality(before, after, &detail), 1);
  EXPECT_EQ(detail, "radius_error 1e-12 -> 2e-06");
  EXPECT_EQ(CompareQuality(after, before, &detail), -1);
  after.quality = nlohmann::json::object();  // a number that went missing is a loss
  EXPECT_EQ(CompareQuality(before, after, &detail), 1);
  // The built-in schemas: NIST's LRE is better higher, by half a digit.
  RunRecord nist_before;
  nist_before.suite = "nist";
  nist_before.problem = "Misra1a";
  nist_before.solver = "ceres";
  nist_before.quality = {{"lre", 9.0}};
  RunRecord nist_after = nist_before;
  nist_after.quality = {{"lre", 8.6}};
  EXPECT_EQ(CompareQuality(nist_before, nist_after, &detail), 0);
  nist_after.quality = {{"lre", 8.4}};
  EXPECT_EQ(CompareQuality(nist_before, nist_after, &detail), 1);
  // A suite this process does not know has no quality to compare.
  RunRecord unknown;
  unknown.suite = "elsewhere";
  unknown.problem = "p";
  unknown.solver = "ceres";
  unknown.quality = {{"radius_error", 1.0}};
  EXPECT_EQ(CompareQuality(unknown, before, &detail), 0);
}

TEST(SuiteTest, TheRegistryRefusesBadSuites) {
  RegisterCircleSuite();
  SuiteRegistry& registry = SuiteRegistry::Global();
  const auto make = [](const SuiteData&) { return std::vector<BenchCase>{}; };
  EXPECT_THROW(registry.Add({.name = "circle", .description = "", .quality = {}, .make = make}),
               std::invalid_argument);
  EXPECT_THROW(registry.Add({.name = "a b", .description = "", .quality = {}, .make = make}),
               std::invalid_argument);
  EXPECT_THROW(registry.Add({.name = "empty", .description = "", .quality = {}, .make = {}}),
               std::invalid_argument);
  EXPECT_THROW(registry.Add({.name = "group",
                             .description = "",
                             .quality = {},
                             .make = {},
                             .members = {"nist", "nowhere"}}),
               std::invalid_argument);
  EXPECT_EQ(registry.Names().front(), "nist");
  EXPECT_THROW(MakeSuite("nowhere", {}), InputError);
}

}  // namespace
}  // namespace suspopt::bench
