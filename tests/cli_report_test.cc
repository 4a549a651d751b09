// End-to-end tests of `suspopt report`: the page's data against the records and commands it comes
// from (the curves equal analyze's, the result design's joints the record's, its curves those of
// the mechanism the command wrote), the escaping that keeps a record's text out of the markup,
// and hostile records refused with one line. The page's template here is a minimal one of the
// test's own, so that the sanitizer tree (which builds no page) runs them too; the built page is
// tested in Chromium (tests/browser/report_page_test.mjs).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace suspopt {
namespace {

using nlohmann::json;
using testing::RunCli;
using testing::Scratch;

const char* const kPrefix = "<html><script type=\"application/json\">";
const char* const kSuffix = "</script></html>\n";

std::string Template(const std::string& dir) {
  const std::string path = dir + "/template.html";
  testing::WriteFile(path, std::string(kPrefix) + "/*SUSPOPT_REPORT_DATA*/" + kSuffix);
  return path;
}

// Runs `report RECORD` into DIR/page.html and returns the page's data.
json Report(const std::string& record, const std::string& dir, int expected_exit = 0) {
  const auto r =
      RunCli("report " + record + " --html " + dir + "/page.html --template " + Template(dir), dir);
  EXPECT_EQ(r.exit_code, expected_exit) << r.stderr_text;
  const std::string page = testing::ReadFile(dir + "/page.html");
  EXPECT_TRUE(page.starts_with(kPrefix) && page.ends_with(kSuffix)) << page.substr(0, 200);
  const std::size_t begin = std::string(kPrefix).size();
  return json::parse(page.substr(begin, page.size() - begin - std::string(kSuffix).size()));
}

// The record of the paper case's synthesis, written to DIR/s.json.
json SynthesisRecord(const std::string& dir) {
  const auto r = RunCli("synthesize " + testing::ExamplePath("paper_3link_rear.yaml") +
                            " --quiet --report " + dir + "/s.json",
                        dir);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return json::parse(testing::ReadFile(dir + "/s.json"));
}

double MaxDifference(const json& a, const json& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].is_null() || b[i].is_null()) {
      EXPECT_EQ(a[i].is_null(), b[i].is_null()) << i;
      continue;
    }
    worst = std::max(worst, std::abs(a[i].get<double>() - b[i].get<double>()));
  }
  return worst;
}

// The analysis' record: one design, its curves those analyze wrote (to the page's 1e-9), its
// wheel centre the record's columns (to the scene's 0.001 mm).
TEST(CliReportTest, AnAnalysisShowsTheCurvesAnalyzeWrote) {
  const std::string dir = Scratch();
  ASSERT_EQ(RunCli("analyze " + testing::ExamplePath("pushrod_front.yaml") + " --quiet --out " +
                       dir + "/a.json",
                   dir)
                .exit_code,
            0);
  const json record = json::parse(testing::ReadFile(dir + "/a.json"));
  const json data = Report(dir + "/a.json", dir);
  ASSERT_EQ(data["designs"].size(), 1u);
  const json& design = data["designs"][0];
  EXPECT_EQ(design["label"], "design");
  EXPECT_TRUE(design["complete"].get<bool>());
  EXPECT_LE(MaxDifference(design["travel"], record["columns"]["travel_mm"]), 1e-12);
  for (const char* column : {"d_toe_deg", "d_camber_deg", "d_track_mm", "coilover_motion_ratio",
                             "rocker_angle_deg", "roll_centre_height_mm"}) {
    ASSERT_TRUE(design["curves"].contains(column)) << column;
    EXPECT_LE(MaxDifference(design["curves"][column], record["columns"][column]), 5e-10) << column;
  }
  json x = json::array(), y = json::array(), z = json::array();
  for (const json& w : design["wheel"]) {
    x.push_back(w["centre"][0]);
    y.push_back(w["centre"][1]);
    z.push_back(w["centre"][2]);
  }
  EXPECT_LE(MaxDifference(x, record["columns"]["wheel_center_x_mm"]), 5e-4);
  EXPECT_LE(MaxDifference(y, record["columns"]["wheel_center_y_mm"]), 5e-4);
  EXPECT_LE(MaxDifference(z, record["columns"]["wheel_center_z_mm"]), 5e-4);
  EXPECT_EQ(data["channel_order"][0], "d_track_mm");
  EXPECT_EQ(data["command"], "analyze");
  EXPECT_EQ(data["mechanism"], record["mechanism"]);
}

// The optimisation's record: the result design's joints are the record's, every joint's envelope
// use is at most 100 % exactly where the record says it is inside, and the result's curves equal
// those of the mechanism optimize wrote (--out), analysed on its own.
TEST(CliReportTest, AnOptimisationShowsTheResultItWrote) {
  const std::string dir = Scratch();
  ASSERT_EQ(
      RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                 " --solver ceres --quiet --report " + dir + "/o.json --out " + dir + "/o.yaml",
             dir)
          .exit_code,
      0);
  ASSERT_EQ(RunCli("analyze " + dir + "/o.yaml --quiet --out " + dir + "/r.json", dir).exit_code,
            0);
  const json record = json::parse(testing::ReadFile(dir + "/o.json"));
  const json result = json::parse(testing::ReadFile(dir + "/r.json"));
  const json data = Report(dir + "/o.json", dir);
  ASSERT_EQ(data["designs"].size(), 2u);
  EXPECT_EQ(data["designs"][0]["label"], "initial");
  const json& design = data["designs"][1];
  EXPECT_EQ(design["label"], "result");
  for (const char* column : {"d_toe_deg", "d_camber_deg", "d_track_mm", "d_wheelbase_mm"}) {
    EXPECT_LE(MaxDifference(design["curves"][column], result["columns"][column]), 1e-7) << column;
  }
  const json* joints = nullptr;
  for (const json& t : data["tables"]) {
    if (t["title"] == "chassis joints") joints = &t;
  }
  ASSERT_NE(joints, nullptr);
  ASSERT_EQ((*joints)["rows"].size(), record["joints"].size());
  for (std::size_t j = 0; j < record["joints"].size(); ++j) {
    const json& r = record["joints"][j];
    const json& row = (*joints)["rows"][j];
    EXPECT_EQ(row[0], r["id"]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(design["joints"][j][k].get<double>(), r["result"][k].get<double>(), 5e-4);
      EXPECT_NEAR(row[1 + k].get<double>(), r["initial"][k].get<double>(), 5e-4);
      EXPECT_NEAR(row[4 + k].get<double>(), r["result"][k].get<double>(), 5e-4);
    }
    EXPECT_NEAR(row[7].get<double>(), r["moved_mm"].get<double>(), 5e-4);
    EXPECT_EQ(row[8].get<double>() <= 100.0 + 1e-6, r["inside_envelope"].get<bool>()) << r["id"];
  }
}

// The Pareto front's record: a design per objective's best, with the front's joints.
TEST(CliReportTest, AParetoFrontShowsTheBestDesignOfEachObjective) {
  const std::string dir = Scratch();
  ASSERT_EQ(RunCli("pareto " + testing::ExamplePath("paper_3link_rear.yaml") +
                       " --population 8 --generations 2 --seed 3 --polish none --quiet --out " +
                       dir + "/front",
                   dir)
                .exit_code,
            0);
  const json record = json::parse(testing::ReadFile(dir + "/front/pareto.json"));
  const json data = Report(dir + "/front/pareto.json", dir);
  std::set<std::size_t> best;
  for (const auto& [objective, entry] : record["best"].items())
    best.insert(entry["design"].get<std::size_t>());
  ASSERT_EQ(data["designs"].size(), best.size() + 1);
  std::size_t k = 1;
  for (const std::size_t d : best) {
    const json& design = data["designs"][k++];
    EXPECT_TRUE(
        design["label"].get<std::string>().starts_with("design " + std::to_string(d) + " (best "))
        << design["label"];
    for (std::size_t j = 0; j < design["joints"].size(); ++j) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(design["joints"][j][c].get<double>(),
                    record["front"][d]["joints"][j][c].get<double>(), 5e-4);
      }
    }
  }
}

// A record's text reaches the page as JSON data only: a string that would close the script
// element and open another is escaped, and reads back unchanged.
TEST(CliReportTest, ARecordsTextCannotBreakOutOfTheDataElement) {
  const std::string dir = Scratch();
  json record = SynthesisRecord(dir);
  const std::string payload = "</script><script>alert(1)</script><!-- & \x1b[31m";
  record["message"] = payload;
  testing::WriteFile(dir + "/s.json", record.dump());
  const json data = Report(dir + "/s.json", dir);
  const std::string page = testing::ReadFile(dir + "/page.html");
  EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(page.find("<!--"), std::string::npos);
  EXPECT_EQ(testing::FirstRawControl(page), std::string::npos);
  bool found = false;
  for (const json& entry : data["summary"]) {
    if (entry[0] == "message") found = entry[1] == payload;
  }
  EXPECT_TRUE(found);
}

// Where the result cannot move over the whole travel, the page shows what it reached, stderr says
// where it stopped, exit 3.
TEST(CliReportTest, AResultThatStopsShortIsReportedWithExitThree) {
  const std::string dir = Scratch();
  json record = SynthesisRecord(dir);
  // The toe link's inner joint 250 mm outboard of its outer one: a link too short to follow the
  // carrier far.
  for (json& joint : record["joints"]) {
    if (joint["id"] == "toe_link.inner") joint["result"] = {-146.39, 560.0, -40.14};
  }
  testing::WriteFile(dir + "/s.json", record.dump());
  const auto r = RunCli(
      "report " + dir + "/s.json --html " + dir + "/page.html --template " + Template(dir), dir);
  EXPECT_EQ(r.exit_code, 3) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("result: "), std::string::npos) << r.stderr_text;
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  EXPECT_TRUE(std::filesystem::exists(dir + "/page.html"));
}

// A travel of 160 001 positions (a 0.001 mm step) is drawn at a step that keeps the page to at
// most 1001, and the page says so: a million-position record cannot make a gigabyte page.
TEST(CliReportTest, AFineTravelIsDrawnAtACoarserStep) {
  const std::string dir = Scratch();
  const std::string mechanism = testing::Replaced(
      testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml")),
      "travel: {from: -80.0, to: 80.0, step: 1.0}", "travel: {from: -80.0, to: 80.0, step: 0.001}");
  testing::WriteFile(dir + "/fine.json",
                     json{{"command", "analyze"}, {"mechanism_file", mechanism}}.dump());
  const json data = Report(dir + "/fine.json", dir);
  const json& travel = data["designs"][0]["travel"];
  EXPECT_LE(travel.size(), 1001u);
  EXPECT_GE(travel.size(), 900u);
  EXPECT_EQ(travel.front(), -80.0);
  EXPECT_EQ(travel.back(), 80.0);
  EXPECT_NE(data["note"].get<std::string>().find("more than 1001 positions"), std::string::npos)
      << data["note"];
}

// Hostile records and command lines: one line, the right status, no page left behind.
std::vector<testing::Case> HostileCases() {
  const std::string t = "/*SUSPOPT_REPORT_DATA*/";
  const std::string mechanism =
      json(testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml"))).dump();
  const auto record = [&](const std::string& command, const std::string& rest) {
    return "{\"command\": \"" + command + "\", \"mechanism_file\": " + mechanism + rest + "}";
  };
  const std::string run = "$S report r.json --html page.html --template t.html";
  const auto c = [&](const char* label, std::string text, int exit_code, std::string message) {
    return testing::Case{.label = label,
                         .input = "",
                         .command = run,
                         .exit_code = exit_code,
                         .message = std::move(message),
                         .files = {},
                         .other_inputs = {{"r.json", std::move(text)}, {"t.html", t}}};
  };
  std::string nul = record("analyze", "");
  nul.insert(5, 1, '\0');
  // Records that once took gigabytes: 16 000 criteria with a field each of their own, a front of
  // 12 000 designs each with a field of its own, 2000 designs to draw, 50 000 carrier points.
  std::string criteria = ", \"criteria\": {";
  for (int k = 0; k < 16000; ++k) {
    criteria += (k ? ", " : "") + std::string("\"c") + std::to_string(k) + "\": {\"f" +
                std::to_string(k) + "\": 1}";
  }
  const std::string ids =
      ", \"joint_ids\": [\"lower_arm.rear\", \"lower_arm.front\", \"toe_link.inner\", "
      "\"upper_arm.rear\", \"upper_arm.front\"]";
  std::string front = ids +
                      ", \"objectives\": [\"rms_toe\"], \"best\": {\"rms_toe\": "
                      "{\"design\": 0}}, \"front\": [";
  for (int k = 0; k < 12000; ++k) {
    front += (k ? ", " : "") + std::string("{\"x") + std::to_string(k) + "\": 1}";
  }
  std::string objectives = ids + ", \"objectives\": [", best = ", \"best\": {",
              designs = ", \"front\": [";
  for (int k = 0; k < 2000; ++k) {
    const std::string name = "\"o" + std::to_string(k) + "\"";
    objectives += (k ? ", " : "") + name;
    best += (k ? ", " : "") + name + ": {\"design\": " + std::to_string(k) + "}";
    designs += (k ? ", " : "") + std::string("{\"joints\": []}");
  }
  std::string carrier = testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml"));
  std::string points;
  for (int k = 0; k < 50000; ++k) points += "  p" + std::to_string(k) + ": [0, 0, 0]\n";
  carrier = testing::Replaced(carrier, "\ncarrier:", "\ncarrier:\n" + points + "#");
  return {
      c("16 000 criteria of their own fields", record("optimize", criteria + "}"), 1,
        "r.json: criteria: 16000 criteria, more than the 1000 a record may hold"),
      c("a criterion's unknown field", record("optimize", ", \"criteria\": {\"toe\": {\"x\": 1}}"),
        1, "r.json: criteria.toe.x: not a field of optimize's criteria"),
      c("a front of 12 000 designs of their own fields", record("pareto", front + "]"), 1,
        "r.json: front[0].x0: not a field of a front design"),
      c("2000 objectives", record("pareto", objectives + "]" + best + "}" + designs + "]"), 1,
        "r.json: objectives: 2000 objectives, more than the 64 a record may hold"),
      c("50 000 carrier points to draw",
        "{\"command\": \"analyze\", \"mechanism_file\": " + json(carrier).dump() + "}", 1,
        "r.json: mechanism_file: 50009 points to draw, more than the 200 a page holds"),
      c("an axle's record",
        "{\"command\": \"optimize\", \"axle\": \"pushrod-axle\", \"mechanism_file\": " + mechanism +
            "}",
        1,
        "r.json: axle: the record of an axle's optimize: the report draws a corner's records; an "
        "axle's page is not built yet"),
      c("not JSON", "{\"command\": ", 1, "r.json: not JSON: "),
      c("a NUL byte", nul, 1, "r.json: byte 6: a NUL byte"),
      c("a list", "[1, 2]", 1, "r.json: command: expected a JSON object"),
      c("no command", "{\"mechanism\": \"x\"}", 1, "r.json: command: missing"),
      c("an unknown command", record("bench", ""), 1,
        "r.json: command: 'bench' is not analyze, synthesize, optimize, identify or pareto"),
      c("a command that is a number", "{\"command\": 3}", 1, "r.json: command: expected a string"),
      c("no mechanism_file", "{\"command\": \"analyze\"}", 1, "r.json: mechanism_file: missing"),
      c("a mechanism_file the reader refuses",
        "{\"command\": \"analyze\", \"mechanism_file\": \"name: x\\nwheel: 3\\n\"}", 1,
        "r.json mechanism_file:1: frame: missing required key 'frame'"),
      c("an optimisation without joints", record("optimize", ""), 1, "r.json: joints: missing"),
      c("a joint that is not the mechanism's",
        record("synthesize", ", \"joints\": [{\"id\": \"arm.x\", \"result\": [0, 0, 0]}]"), 1,
        "r.json: joints[0].id: no chassis joint 'arm.x' in the mechanism"),
      c("a joint given twice",
        record("synthesize",
               ", \"joints\": [{\"id\": \"toe_link.inner\", \"result\": [0, 0, 0]}, "
               "{\"id\": \"toe_link.inner\", \"result\": [0, 0, 0]}]"),
        1, "r.json: joints[1].id: joint 'toe_link.inner' appears twice"),
      c("a missing joint",
        record("synthesize", ", \"joints\": [{\"id\": \"toe_link.inner\", \"result\": [0, 0, 0]}]"),
        1, "r.json: joints: no result for joint 'lower_arm.rear'"),
      c("an absurd coordinate",
        record("optimize",
               ", \"joints\": [{\"id\": \"toe_link.inner\", \"result\": [1e300, 0, 0]}]"),
        1, "r.json: joints[0].result: expected finite coordinates within ±100000 mm"),
      c("two coordinates",
        record("optimize", ", \"joints\": [{\"id\": \"toe_link.inner\", \"result\": [1, 2]}]"), 1,
        "r.json: joints[0].result: expected three coordinates, mm"),
      c("a number too large for a double", "{\"command\": 1e999}", 1, "r.json: not JSON: "),
      c("a Pareto record with other joints",
        record("pareto", ", \"joint_ids\": [\"a.b\"], \"front\": [], \"best\": {}"), 1,
        "r.json: joint_ids: expected the mechanism's chassis joints, in its order"),
      c("a Pareto best design beyond the front",
        record("pareto",
               ", \"joint_ids\": [\"lower_arm.rear\", \"lower_arm.front\", \"toe_link.inner\", "
               "\"upper_arm.rear\", \"upper_arm.front\"], \"objectives\": [\"rms_toe\"], "
               "\"front\": [{\"joints\": []}], \"best\": {\"rms_toe\": {\"design\": 7}}"),
        1, "r.json: best.rms_toe.design: expected a design of the front, 0 to 0"),
      testing::Case{.label = "a template without the placeholder",
                    .input = "",
                    .command = run,
                    .exit_code = 1,
                    .message = "t.html: not the report's page template",
                    .files = {},
                    .other_inputs = {{"r.json", record("analyze", "")}, {"t.html", "<html>"}}},
      testing::Case{.label = "a missing template",
                    .input = "",
                    .command = "$S report r.json --html page.html --template none.html",
                    .exit_code = 1,
                    .message = "none.html: cannot open the report page template",
                    .files = {},
                    .other_inputs = {{"r.json", record("analyze", "")}}},
      testing::Case{.label = "the page over its record",
                    .input = "",
                    .command = "$S report r.json --html r.json --template t.html",
                    .exit_code = 2,
                    .message = "r.json",
                    .files = {},
                    .other_inputs = {{"r.json", record("analyze", "")}, {"t.html", t}}},
      testing::Case{.label = "no --html",
                    .input = "",
                    .command = "$S report r.json",
                    .exit_code = 2,
                    .message = "--html is required",
                    .files = {},
                    .other_inputs = {{"r.json", record("analyze", "")}}},
  };
}

class CliReportHostileTest : public ::testing::TestWithParam<testing::Case> {};
TEST_P(CliReportHostileTest, RefusesWithOneLine) { testing::Check(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Table, CliReportHostileTest, ::testing::ValuesIn(HostileCases()));

}  // namespace
}  // namespace suspopt
