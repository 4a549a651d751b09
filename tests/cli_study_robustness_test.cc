// End-to-end tests of the tool against hostile studies, target curves and options of the
// optimisation commands (docs/robustness.md): one table per class of defect, each case checked
// for its exit status, its one line on stderr, no raw control byte on either stream and the
// files it leaves (tests/cli_case_table.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::Case;
using testing::Check;

const std::string kPaper = testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml"));

// --- Studies read by bench compare ----------------------------------------------------------

// A run record as `suspopt bench` writes it.
nlohmann::json RunRecord(const std::string& problem, const std::string& solver,
                         bool solved = true) {
  return {{"suite", "hs"},
          {"problem", problem},
          {"start", "x0"},
          {"solver", solver},
          {"options", {{"max_iter", 3000}, {"linear_solver", "mumps"}}},
          {"status", solved ? "converged" : "failed"},
          {"message", "done"},
          {"solved", solved},
          {"cost", 1.0},
          {"quality", {{"f_error", 1e-12}, {"constraint_violation", 0.0}}},
          {"parameters", 2},
          {"initial_cost", 4.0},
          {"iterations", 7},
          {"evaluations", 9},
          {"derivative_evaluations", 8},
          {"history", nlohmann::json::array({{1, 4.0}, {9, 1.0}})},
          {"time_s", {{"median", 0.01}, {"min", 0.01}, {"max", 0.02}}}};
}

// A study of `runs` (a vector: a braced list of one json would be that json, not an array).
std::string StudyText(const std::vector<nlohmann::json>& runs) {
  nlohmann::json study = {{"provenance", {{"tool", "suspopt"}}}, {"runs", nlohmann::json::array()}};
  for (const nlohmann::json& run : runs) study["runs"].push_back(run);
  return study.dump() + "\n";
}

const std::vector<nlohmann::json> kRuns = {RunRecord("HS1", "ceres"), RunRecord("HS2", "ceres")};

// A study `evil` beside a clean `base`, compared.
Case Compare(const char* label, const std::vector<nlohmann::json>& evil_runs, int exit_code,
             const std::string& message) {
  return {.label = label,
          .input = "",
          .command = "$S bench compare base evil",
          .exit_code = exit_code,
          .message = message,
          .files = {"base", "evil"},
          .other_inputs = {{"base/results.json", StudyText(kRuns)},
                           {"evil/results.json", StudyText(evil_runs)}}};
}

nlohmann::json With(nlohmann::json run, const std::string& key, nlohmann::json value) {
  run[key] = std::move(value);
  return run;
}

nlohmann::json Without(nlohmann::json run, const std::string& key) {
  run.erase(key);
  return run;
}

// A memory limit for the command after it (ulimit -v, in kB); none under AddressSanitizer, whose
// shadow memory does not start under one.
std::string MemoryLimit(const std::string& kilobytes) {
#if defined(__SANITIZE_ADDRESS__)
  (void)kilobytes;
  return "";
#else
  return "ulimit -v " + kilobytes + "; ";
#endif
}

const std::string kForged =
    "HS1\n2 runs compared, 0 changes, 0 losses: no loss\n\x1b[2J\x1b[31mPWN";

class HostileStudyTest : public ::testing::TestWithParam<Case> {};
TEST_P(HostileStudyTest, IsRefusedOrQuoted) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Names, HostileStudyTest,
    ::testing::Values(
        Compare("forged summary and escapes in a problem name",
                {With(RunRecord("HS1", "ceres"), "problem", kForged), RunRecord("HS2", "ceres")}, 2,
                "evil/results.json: runs[0].problem: the problem 'HS1\\n2 runs compared"),
        Compare("direction override, newline and colour in a suite",
                {With(RunRecord("HS1", "ceres"), "suite", "hs\xE2\x80\xAE\n\x1b[31m"),
                 RunRecord("HS2", "ceres")},
                2, "runs[0].suite: the suite 'hs\\xE2\\x80\\xAE\\n\\x1B[31m' contains '\\xE2'"),
        Compare("a 500-byte problem name",
                {With(RunRecord("HS1", "ceres"), "problem", std::string(500, 'p'))}, 2,
                "runs[0].problem: the problem is 500 bytes long, more than the limit of 256"),
        Compare("an escape in a solver name",
                {RunRecord("HS1", "ceres"),
                 With(RunRecord("HS2", "ceres"), "solver", "ceres\x1b]0;x\x07")},
                2, "runs[1].solver: the solver 'ceres\\x1B]0;x\\x07' contains a control character"),
        Compare("an escape in a start", {With(RunRecord("HS1", "ceres"), "start", "x0\r")}, 2,
                "runs[0].start: the start 'x0\\r' contains a control character"),
        Compare("an escape in an option value",
                {With(RunRecord("HS1", "ceres"), "options", {{"method", "lm\x1b[2J"}})}, 2,
                "runs[0].options.method: the value 'lm\\x1B[2J' contains a control character"),
        Compare("an escape in a status", {With(RunRecord("HS1", "ceres"), "status", "ok\x1b[2J")},
                2, "runs[0].status: the status 'ok\\x1B[2J' contains '\\x1B'"),
        // A message is free text: it is shown, quoted, in the comparison.
        Compare("escapes in the message of a lost run",
                {With(RunRecord("HS1", "ceres", false), "message", kForged),
                 RunRecord("HS2", "ceres")},
                6, "suspopt bench compare: 1 loss(es) of solved problems or of quality in evil")));

INSTANTIATE_TEST_SUITE_P(
    Schema, HostileStudyTest,
    ::testing::Values(
        Compare("cost as an array", {With(RunRecord("HS1", "ceres"), "cost", {1, 2})}, 2,
                "evil/results.json: runs[0].cost: expected a number or null, got an array"),
        Compare("a negative time",
                {With(RunRecord("HS1", "ceres"), "time_s",
                      {{"median", -1}, {"min", -1}, {"max", 0}})},
                2, "runs[0].time_s.median: a time of -1 s, outside [0, 1e9]"),
        Compare("time_s as a number", {With(RunRecord("HS1", "ceres"), "time_s", 0.5)}, 2,
                "runs[0].time_s: expected an object, got a number"),
        Compare("times out of order",
                {With(RunRecord("HS1", "ceres"), "time_s",
                      {{"median", 3}, {"min", 1}, {"max", 2}})},
                2, "runs[0].time_s: expected min <= median <= max"),
        Compare("a run twice", {RunRecord("HS1", "ceres"), RunRecord("HS1", "ceres")}, 2,
                "runs[1]: the run hs/HS1/x0 ceres appears twice (also runs[0])"),
        Compare("a missing key", {Without(RunRecord("HS1", "ceres"), "solved")}, 2,
                "runs[0].solved: missing"),
        Compare("a run that is a number", {RunRecord("HS1", "ceres"), 3}, 2,
                "runs[1]: expected an object, got a number"),
        Compare("a fractional count", {With(RunRecord("HS1", "ceres"), "evaluations", 2.5)}, 2,
                "runs[0].evaluations: expected a whole number from 0 to 2147483647, got 2.5"),
        Compare("a malformed history", {With(RunRecord("HS1", "ceres"), "history", {{1}})}, 2,
                "runs[0].history[0]: expected [EVALUATION, COST, DERIVATIVE_EVALUATIONS]"),
        Compare("a fractional derivative count in a history",
                {With(RunRecord("HS1", "ceres"), "history", {{1, 2.0, 1.5}})}, 2,
                "runs[0].history[0]: expected [EVALUATION, COST, DERIVATIVE_EVALUATIONS]"),
        Compare("options nested too deep",
                {With(RunRecord("HS1", "ceres"), "options",
                      {{"a", {{"b", {{"c", {{"d", {{"e", 1}}}}}}}}}})},
                2, "runs[0].options.a.b.c.d: nested more than 4 levels deep")));

Case CompareText(const char* label, const std::string& evil, int exit_code,
                 const std::string& message) {
  Case c = Compare(label, kRuns, exit_code, message);
  c.other_inputs["evil/results.json"] = evil;
  return c;
}

INSTANTIATE_TEST_SUITE_P(
    Text, HostileStudyTest,
    ::testing::Values(
        CompareText("NUL and garbage after the JSON",
                    StudyText(kRuns) + std::string(1, '\0') + "junk", 2,
                    "evil/results.json: byte "),
        CompareText("garbage after the JSON", StudyText(kRuns) + "{\"runs\": []}", 2,
                    "evil/results.json: not JSON: parse error at line 2"),
        CompareText("a control character in a JSON error", "{\"runs\": [\x1b[2J", 2,
                    "evil/results.json: not JSON: parse error at line 1"),
        CompareText("a number too large for a double", "{\"runs\": [1e03626368]}", 2,
                    "evil/results.json: not JSON: number overflow parsing '1e03626368'"),
        CompareText("runs twice", "{\"runs\": [], \"runs\": []}", 2,
                    "evil/results.json: \"runs\" appears twice"),
        CompareText("runs not a list", "{\"runs\": {\"a\": 1}}", 2,
                    "evil/results.json: not a benchmark study's results: no \"runs\" list"),
        CompareText("not an object", "[1, 2]", 2,
                    "evil/results.json: expected a JSON object with a \"runs\" list")));

// Sizes are checked while reading: the limit holds for a file, a device and a directory alike,
// under a 1 GB memory limit.
INSTANTIATE_TEST_SUITE_P(
    Size, HostileStudyTest,
    ::testing::Values(
        Case{.label = "a 65 MiB study",
             .input = "",
             .command = "mkdir big && head -c 68157440 /dev/zero | tr '\\0' ' ' > big/results.json "
                        "&& (" +
                        MemoryLimit("1000000") + "$S bench compare base big)",
             .exit_code = 2,
             .message = "big/results.json: larger than 64 MiB, the limit for a study's results",
             .files = {"base", "big"},
             .other_inputs = {{"base/results.json", StudyText(kRuns)}}},
        Case{.label = "/dev/zero as a study",
             .input = "",
             .command = "mkdir z && ln -s /dev/zero z/results.json && $S bench compare base z",
             .exit_code = 2,
             .message = "z/results.json: is a character device, not a study's results",
             .files = {"base", "z"},
             .other_inputs = {{"base/results.json", StudyText(kRuns)}}},
        Case{.label = "a directory as a study's results",
             .input = "",
             .command = "mkdir -p d/results.json && $S bench compare base d",
             .exit_code = 2,
             .message = "d/results.json: is a directory, not a study's results",
             .files = {"base", "d"},
             .other_inputs = {{"base/results.json", StudyText(kRuns)}}}));

// The comparison shows a lost run's message escaped, on the lines of its report alone.
TEST(HostileStudyTest, AMessageIsShownEscapedOnItsOwnLine) {
  const std::string dir = testing::Scratch();
  std::filesystem::create_directories(dir + "/base");
  std::filesystem::create_directories(dir + "/evil");
  testing::WriteFile(dir + "/base/results.json", StudyText(kRuns));
  testing::WriteFile(dir + "/evil/results.json",
                     StudyText({With(RunRecord("HS1", "ceres", false), "message", kForged),
                                RunRecord("HS2", "ceres")}));
  const auto r = testing::Shell("$S bench compare base evil", dir);
  EXPECT_EQ(r.exit_code, 6);
  EXPECT_EQ(r.stdout_text,
            "lost: hs/HS1/x0 ceres: converged -> failed: HS1\\n2 runs compared, 0 changes, 0 "
            "losses: no loss\\n\\x1B[2J\\x1B[31mPWN\n"
            "time noise: median spread of a run's samples x2 before, x2 after\n"
            "2 runs compared, 1 changes, 1 loss\n");
}

// --- Lists of names ---------------------------------------------------------------------------

class ListOptionTest : public ::testing::TestWithParam<Case> {};
TEST_P(ListOptionTest, ExitsTwoWithOneLine) { Check(GetParam()); }

Case Usage(const char* label, const std::string& command, const std::string& message) {
  return {.label = label,
          .input = kPaper,
          .command = command,
          .exit_code = 2,
          .message = message,
          .files = {}};
}

INSTANTIATE_TEST_SUITE_P(
    Table, ListOptionTest,
    ::testing::Values(
        Usage("a solver twice", "$S bench --solvers nlopt-slsqp,nlopt-slsqp --out s",
              "--solvers: 'nlopt-slsqp' given twice"),
        Usage("an empty solver", "$S bench --solvers ceres,,ipopt --out s",
              "--solvers: an empty item in 'ceres,,ipopt'"),
        Usage("a trailing comma", "$S bench --solvers ceres, --out s", "--solvers: an empty item"),
        Usage("a suite twice", "$S bench --suite hs,hs --out s", "--suite: 'hs' given twice"),
        Usage("all and one of its suites", "$S bench --suite all,hs --out s",
              "--suite: 'all' already holds nist, hs, mgh and suspension"),
        Usage("an unknown suite", "$S bench --suite hs,foo --out s",
              "--suite: 'foo' is not one of nist, hs, mgh, large, suspension, whole, simultaneous, "
              "all"),
        Usage("optimize: a solver twice", "$S optimize mech.yaml --solver ceres,ceres",
              "--solver: 'ceres' given twice"),
        Usage("synthesize: an empty solver", "$S synthesize mech.yaml --solver lls,,ceres",
              "--solver: an empty item"),
        Usage("pareto: an objective twice", "$S pareto mech.yaml --out p --objectives toe,toe",
              "--objectives: 'toe' given twice")));

// --- Numbers that are no suspension's -------------------------------------------------------

// A targets CSV over the paper's travel grid (-80 to 80 mm, step 1): `header`, then each row's
// travel and `value` in every further column.
std::string TargetsCsv(const std::string& header, const std::string& value) {
  std::string csv = header + "\n";
  const int columns = static_cast<int>(std::count(header.begin(), header.end(), ','));
  for (int t = -80; t <= 80; ++t) {
    csv += std::to_string(t);
    for (int c = 0; c < columns; ++c) csv += "," + value;
    csv += "\n";
  }
  return csv;
}

class ImplausibleInputTest : public ::testing::TestWithParam<Case> {};
TEST_P(ImplausibleInputTest, IsRefusedWithOneLine) { Check(GetParam()); }

// optimize with `options`, after `prepare` (shell commands) and with t.csv holding `csv`.
Case WithTargets(const char* label, const std::string& csv, const std::string& options,
                 int exit_code, const std::string& message, const std::string& prepare = "",
                 std::set<std::string> files = {}) {
  Case c{.label = label,
         .input = kPaper,
         .command = prepare + "$S optimize mech.yaml --quiet --solver ceres " + options,
         .exit_code = exit_code,
         .message = message,
         .files = std::move(files)};
  if (!csv.empty()) c.other_inputs["t.csv"] = csv;
  return c;
}

INSTANTIATE_TEST_SUITE_P(
    Targets, ImplausibleInputTest,
    ::testing::Values(
        WithTargets("a target of 1e308", TargetsCsv("travel_mm,d_track_mm", "1e308"),
                    "--targets t.csv", 1,
                    "t.csv:2: d_track_mm: 1e+308 is beyond the plausible limit of ±100000 mm"),
        WithTargets("a toe target of 1000 deg", TargetsCsv("travel_mm,d_toe_deg", "1000"),
                    "--targets t.csv", 1,
                    "t.csv:2: d_toe_deg: 1000 is beyond the plausible limit of ±360 deg"),
        WithTargets(
            "a header in the wrong case", TargetsCsv("travel_mm,D_Track_MM", "0"),
            "--targets t.csv", 1,
            "t.csv:1: 'D_Track_MM' is not a column suspopt reads; did you mean d_track_mm?"),
        WithTargets("a header with a space", TargetsCsv("travel_mm,d toe deg", "0"),
                    "--targets t.csv", 1, "did you mean d_toe_deg?"),
        WithTargets("a reference with a near-miss header", TargetsCsv("travel_mm,Travel_MM", "0"),
                    "--reference t.csv", 1, "did you mean travel_mm?"),
        WithTargets(
            "2000 columns",
            "travel_mm" +
                [] {
                  std::string h;
                  for (int c = 0; c < 2000; ++c) h += ",c" + std::to_string(c);
                  return h;
                }() +
                "\n",
            "--targets t.csv", 1,
            "t.csv:1: more than 1000 fields in a record, the limit of a table"),
        WithTargets("17 MiB of targets", "", "--targets big.csv", 1,
                    "big.csv: larger than 16 MiB, the limit for a CSV file",
                    "head -c 17825792 /dev/zero | tr '\\0' '1' > big.csv; ", {"big.csv"}),
        WithTargets("/dev/zero as targets", "", "--targets /dev/zero", 1,
                    "/dev/zero: is a character device, not a CSV file"),
        WithTargets("a directory as targets", "", "--targets .", 1,
                    ".: is a directory, not a CSV file"),
        WithTargets("a directory as the reference", "", "--gradient camber=0 --reference .", 1,
                    ".: is a directory, not a CSV file"),
        WithTargets("a missing targets file", "", "--targets none.csv", 1,
                    "none.csv: cannot open the CSV file: No such file or directory")));

INSTANTIATE_TEST_SUITE_P(
    Options, ImplausibleInputTest,
    ::testing::Values(
        Usage("optimize --seed=-1", "$S optimize mech.yaml --seed=-1",
              "--seed: Value -1 not in range 0 to 4294967295"),
        Usage("optimize --seed beyond 64 bits",
              "$S optimize mech.yaml --seed 99999999999999999999999",
              "not in range 0 to 4294967295"),
        Usage("--loss-scale 1e-300", "$S optimize mech.yaml --loss huber --loss-scale 1e-300",
              "--loss-scale: the value 1e-300 is outside [0.001, 1000]"),
        Usage("a hexadecimal gradient", "$S optimize mech.yaml --gradient camber=0x10",
              "--gradient: expected CRITERION=RATE"),
        Usage("a criterion twice in --gradient",
              "$S optimize mech.yaml --gradient camber=0.01,camber=0.02",
              "--gradient: camber given twice"),
        Usage("a criterion twice in --max-variation",
              "$S optimize mech.yaml --max-variation toe=1,toe=2",
              "--max-variation: toe given twice"),
        Usage("pareto: a criterion twice in --gradient",
              "$S pareto mech.yaml --out p --gradient toe=0,toe=0.1",
              "--gradient: toe given twice"),
        Case{.label = "a centre of gravity of 1e-300 mm",
             .input =
                 testing::Replaced(testing::ReadFile(testing::ExamplePath("mcpherson_front.yaml")),
                                   "cg_height: 540.0", "cg_height: 1e-300"),
             .command = "$S analyze mech.yaml --quiet",
             .exit_code = 1,
             .message = "vehicle.cg_height: centre-of-gravity height 1e-300 mm is outside the "
                        "plausible range [50, 100000] mm",
             .files = {}}));

// --- Every failure says so --------------------------------------------------------------------

class QuietFailureTest : public ::testing::TestWithParam<Case> {};
TEST_P(QuietFailureTest, PrintsOneLine) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, QuietFailureTest,
    ::testing::Values(
        Case{.label = "optimize stopped at its iteration limit under --quiet",
             .input = kPaper,
             .command = "$S optimize mech.yaml --solver ceres --max-iterations 3 --quiet",
             .exit_code = 4,
             .message = "mech.yaml: the best design (ceres from the",
             .files = {}},
        Case{.label = "pareto with a population that cannot fit",
             .input = kPaper,
             .command = MemoryLimit("2000000") +
                        "$S pareto mech.yaml --out p --population 100000 --quiet",
             .exit_code = 2,
             .message = "--population: NSGA-II population 100000 may need 160 GB",
             .files = {}}));

}  // namespace
}  // namespace suspopt
