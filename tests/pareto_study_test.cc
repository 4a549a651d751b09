#include "usecases/pareto_study.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/error.h"
#include "test_support.h"

namespace suspopt {
namespace {

ParetoStudySpec QuickSpec() {
  ParetoStudySpec spec;
  spec.mechanism_path = "paper_3link_rear.yaml";
  spec.objectives = {"toe", "camber"};
  spec.population = 8;
  spec.generations = 2;
  spec.seed = 3;
  spec.polish = "none";
  return spec;
}

// The study's report and its writers agree with the front they were made from.
TEST(ParetoStudyTest, ReportsTheFrontItFound) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const ParetoStudySpec spec = QuickSpec();
  const ParetoStudy study(mechanism, spec);
  EXPECT_EQ(study.names(), (std::vector<std::string>{"rms_toe", "rms_camber"}));
  const ParetoReport report = study.Run();
  ASSERT_FALSE(report.search.front.empty());
  ASSERT_TRUE(report.initial_assembles);
  EXPECT_EQ(report.reference_kind, "initial design");
  EXPECT_EQ(report.reference, report.search.initial_objectives);
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : report.search.front) points.push_back(d.objectives);
  EXPECT_DOUBLE_EQ(report.hypervolume, Hypervolume(points, report.reference));
  EXPECT_EQ(report.designs.size(), report.search.front.size());
  // front.csv: a header and one row per design, each with two objectives and 3 per joint.
  std::istringstream csv(FrontCsv(report));
  std::string line;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','),
              static_cast<long>(2 + 3 * mechanism.chassis_joints().size()))
        << line;
    ++rows;
  }
  EXPECT_EQ(rows, report.search.front.size() + 1);
  const nlohmann::json json = ToJson(report, spec);
  EXPECT_EQ(json["front"].size(), report.search.front.size());
  EXPECT_DOUBLE_EQ(json["hypervolume"]["value"].get<double>(), report.hypervolume);
  const std::size_t best = report.BestIn(1);
  EXPECT_EQ(json["best"]["rms_camber"]["design"].get<std::size_t>(), best);
  for (const ParetoDesign& d : report.search.front) {
    EXPECT_GE(d.objectives[1], report.search.front[best].objectives[1]);
  }
}

TEST(ParetoStudyTest, RefusesWhatItCannotStudy) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const std::vector<std::pair<std::string, ParetoStudySpec>> cases = [] {
    std::vector<std::pair<std::string, ParetoStudySpec>> c;
    ParetoStudySpec one = QuickSpec();
    one.objectives = {"toe"};
    c.emplace_back("objectives: a Pareto front needs at least two objectives", one);
    ParetoStudySpec unknown = QuickSpec();
    unknown.objectives = {"toe", "tow"};
    c.emplace_back("objectives: unknown criterion 'tow'", unknown);
    ParetoStudySpec reference = QuickSpec();
    reference.reference = {1.0, 2.0, 3.0};
    c.emplace_back("reference: 2 values expected", reference);
    ParetoStudySpec population = QuickSpec();
    population.population = 10;
    c.emplace_back("population: NSGA-II population", population);
    return c;
  }();
  // The library speaks of its spec's fields, never of the command line's options.
  for (const auto& [message, spec] : cases) {
    try {
      ParetoStudy study(mechanism, spec);
      ADD_FAILURE() << message << ": not refused";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.spec(), "ParetoStudySpec");
      EXPECT_EQ(std::string(e.what()).find("ParetoStudySpec::" + message), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace suspopt
