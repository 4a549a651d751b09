#include "benchmarks/study.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "benchmarks/bench_report.h"
#include "cli_test_support.h"
#include "core/common/error.h"

namespace suspopt::bench {
namespace {

RunRecord MakeRun(const std::string& problem, const std::string& solver) {
  RunRecord r;
  r.suite = "hs";
  r.problem = problem;
  r.start = "x0";
  r.solver = solver;
  r.options = {{"portfolio", {{{"solver", "ceres"}, {"options", {{"max_iterations", 3}}}}}}};
  r.status = "iteration_limit";
  r.message = "stopped: \x1b[2J is kept as it was written";
  r.solved = false;
  r.cost = 2.5;
  r.quality = {{"f_error", 1e-3}, {"rms_deviation", {{"track", 0.1}, {"toe", nullptr}}}};
  r.parameters = 3;
  r.iterations = -1;
  r.evaluations = 12;
  r.derivative_evaluations = 4;
  r.history = {{1, 9.0}, {12, 2.5}};
  r.time_median_s = 0.2;
  r.time_min_s = 0.1;
  r.time_max_s = 0.3;
  r.time_samples_s = {0.1, 0.2, 0.3};
  r.x = {1.0, std::numeric_limits<double>::quiet_NaN(), -2.5};
  r.gradient_norm = 1e-9;
  return r;
}

// What a study writes, the reader gives back: every field of every run (NaN costs as null and
// back), the provenance; the reports' own results.json included.
TEST(StudyTest, ReadsBackWhatAStudyWrites) {
  const std::vector<RunRecord> runs = {MakeRun("HS1", "ceres+nlopt-bobyqa"), MakeRun("HS2", "lls")};
  const std::string dir = testing::Scratch() + "/study";
  WriteReports(runs, 1.5, {{"tool", "suspopt"}}, dir);
  const Study study = ReadStudy(dir);
  EXPECT_EQ(study.dir, dir);
  EXPECT_EQ(study.provenance, (nlohmann::json{{"tool", "suspopt"}}));
  ASSERT_EQ(study.runs.size(), runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(ToJson(study.runs[k]), ToJson(runs[k])) << k;
    EXPECT_EQ(study.runs[k].id(), runs[k].id());
  }
  RunRecord unknown = MakeRun("HS3", "ipopt");
  unknown.cost = std::numeric_limits<double>::quiet_NaN();
  const RunRecord back = RunRecordFromJson(ToJson(unknown), "run");
  EXPECT_TRUE(std::isnan(back.cost));
  EXPECT_EQ(back.iterations, -1);
  EXPECT_EQ(back.time_samples_s, (std::vector<double>{0.1, 0.2, 0.3}));
  ASSERT_EQ(back.x.size(), 3u);
  EXPECT_TRUE(std::isnan(back.x[1]));
  EXPECT_EQ(back.gradient_norm, 1e-9);
  // A study written before x, gradient_norm and the samples were recorded still reads.
  nlohmann::json older = ToJson(unknown);
  older.erase("x");
  older.erase("gradient_norm");
  older["time_s"].erase("samples");
  const RunRecord old = RunRecordFromJson(older, "run");
  EXPECT_TRUE(old.x.empty());
  EXPECT_TRUE(std::isnan(old.gradient_norm));
  EXPECT_TRUE(old.time_samples_s.empty());
}

// A refused study is one InputError (ParseStudy) or UsageError (ReadStudy) naming the file and,
// for a run, its index and key.
TEST(StudyTest, RefusalsNameTheRunAndTheKey) {
  nlohmann::json good = ToJson(MakeRun("HS1", "ceres"));
  const auto refusal = [](const std::string& text) {
    try {
      ParseStudy(text, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json bad = good;
  bad["parameters"] = -1;
  EXPECT_EQ(refusal(nlohmann::json{{"runs", {good, bad}}}.dump()),
            "s.json: runs[1].parameters: expected a whole number from 0 to 2147483647, got -1");
  bad = good;
  bad["time_s"]["samples"] = {0.1, 0.5};
  EXPECT_EQ(refusal(nlohmann::json{{"runs", {bad}}}.dump()),
            "s.json: runs[0].time_s.samples: expected times within [min, max]");
  bad = good;
  bad["x"] = {1.0, "two"};
  EXPECT_EQ(refusal(nlohmann::json{{"runs", {bad}}}.dump()),
            "s.json: runs[0].x: expected numbers or nulls");
  EXPECT_EQ(refusal("{\"runs\": [], \"wall_time_s\": \"x\"}"),
            "s.json: wall_time_s: expected a number of seconds");
  EXPECT_EQ(refusal("{\"runs\": [], \"provenance\": 1}"), "s.json: provenance: expected an object");
  using namespace std::string_literals;
  EXPECT_EQ(refusal("{\"runs\": []}\n\n\n\0x"s),
            "s.json: byte 16: a NUL byte: not the JSON text of a study");
  EXPECT_EQ(refusal("{\"runs\": []}"), "no error");
  const std::string dir = testing::Scratch() + "/empty";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(ReadStudy(dir), UsageError);
}

}  // namespace
}  // namespace suspopt::bench
