// One sign for every criterion, end to end (docs/conventions.md): what `optimize --gradient C=R`
// aims at is what `analyze --out` reads in C's column, for every example as a left wheel and
// mirrored to a right one.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/criterion.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

struct Corner {
  std::string file;
  bool right;  // mirrored through Y = 0
};

void PrintTo(const Corner& c, std::ostream* os) { *os << c.file << (c.right ? " right" : " left"); }

// The example as a left wheel, or mirrored through the centre plane into a right one (the same
// frame; the static camber and toe, conventional, stay), without its synthesis block: a gradient
// is then the only target, and the envelope the default one.
std::string WriteCorner(const Corner& corner, const std::string& dir) {
  MechanismDescription d = testing::LoadExample(corner.file).description();
  if (corner.right) {
    const auto mirror = [](Vec3& p) { p.y() = -p.y(); };
    mirror(d.wheel.center);
    if (d.wheel.axis_point) mirror(*d.wheel.axis_point);
    for (CarrierPoint& p : d.carrier) mirror(p.position);
    for (Link& link : d.links) {
      for (ChassisJoint& j : link.chassis) mirror(j.position);
    }
    if (d.steering) mirror(d.steering->direction);
    for (RockerDescription& rocker : d.rockers) {
      for (Vec3& p : rocker.axis) mirror(p);
      mirror(rocker.rod.point);
      mirror(rocker.rod.rocker_point);
    }
    for (DamperDescription& damper : d.dampers) {
      mirror(damper.chassis);
      mirror(damper.point);
    }
  }
  d.synthesis.reset();
  std::ostringstream text;
  WriteMechanismFile(d, text, corner.file + (corner.right ? " mirrored" : ""));
  const std::string path = dir + "/corner.yaml";
  testing::WriteFile(path, text.str());
  return path;
}

CsvTable Analyze(const std::string& mechanism, const std::string& out) {
  const auto r = RunCli("analyze " + mechanism + " --quiet --out " + out, Scratch());
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return ReadCsvTable(out);
}

// Least-squares slope through the design point: Σ c t / Σ t².
double Slope(const std::vector<double>& travel, const std::vector<double>& curve) {
  double ct = 0.0, tt = 0.0;
  for (std::size_t i = 0; i < travel.size(); ++i) {
    ct += curve[i] * travel[i];
    tt += travel[i] * travel[i];
  }
  return ct / tt;
}

class SignConventionTest : public ::testing::TestWithParam<Corner> {};

class MirrorTest : public ::testing::TestWithParam<std::string> {};

// A right wheel is the left one mirrored: every conventional column is the same, and the paper's
// lateral ones change sign (its δ, γ and dE are measured along the file's Y), as do the
// coordinates along Y and the steer angle (ISO 8855's rotation about the vertical, which a
// mirror reverses: the left wheel's toe-in turns it right, the right wheel's left).
TEST_P(MirrorTest, AMirroredCornerReadsTheSame) {
  const std::string dir = Scratch();
  const CsvTable left = Analyze(WriteCorner({GetParam(), false}, dir), dir + "/left.csv");
  const CsvTable right = Analyze(WriteCorner({GetParam(), true}, dir), dir + "/right.csv");
  ASSERT_EQ(left.rows(), right.rows());
  int compared = 0;
  for (const std::string& name : left.names) {
    const bool lateral = name.find("_y_mm") != std::string::npos;
    const bool flips = lateral || name == "paper_delta_deg" || name == "paper_gamma_deg" ||
                       name == "paper_d_delta_deg" || name == "paper_d_gamma_deg" ||
                       name == "paper_dE_mm" || name == "steer_deg";
    const std::vector<double>& a = *left.Find(name);
    const std::vector<double>* b = right.Find(name);
    ASSERT_NE(b, nullptr) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isinf(a[i])) continue;
      EXPECT_NEAR((flips ? -1.0 : 1.0) * a[i], (*b)[i], 1e-7 * std::max(1.0, std::abs(a[i])))
          << name << " at " << (*left.Find("travel_mm"))[i];
    }
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

// The target of --gradient C=R is R × travel in C's column's sign: optimize reports, for the
// design, exactly the RMS of (column − R·travel)/tolerance that analyze's CSV gives.
TEST_P(SignConventionTest, AGradientTargetIsReadInItsCriterionsColumn) {
  const std::string dir = Scratch();
  const std::string mechanism = WriteCorner(GetParam(), dir);
  const CsvTable table = Analyze(mechanism, dir + "/design.csv");
  const std::vector<double>& travel = *table.Find("travel_mm");
  for (const Criterion& criterion : PaperCriteria()) {
    const std::vector<double>& column = *table.Find(criterion.channel);
    const double rate = Slope(travel, column) + 0.01;
    char gradient[96];
    std::snprintf(gradient, sizeof gradient, "%s=%.17g", std::string(criterion.name).c_str(), rate);
    const std::string report = dir + "/report.json";
    const auto r = RunCli("optimize " + mechanism + " --gradient " + gradient +
                              " --solver ceres --max-iterations 1 --quiet --report " + report,
                          dir);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.stderr_text;
    const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
    double sum = 0.0;
    for (std::size_t i = 0; i < travel.size(); ++i) {
      const double d = (column[i] - rate * travel[i]) / criterion.tolerance;
      sum += d * d;
    }
    const double expected = std::sqrt(sum / static_cast<double>(travel.size()));
    const double reported =
        json["criteria"][std::string(criterion.name)]["initial_weighted_rms_deviation"];
    EXPECT_NEAR(reported, expected, 1e-6 * std::max(1.0, expected)) << criterion.name;
  }
}

// And the optimisation follows it: asked for a camber gain and a bump steer away from the
// design's, the result's slopes (from analyze --out of the written file) move at least halfway
// there, in the sign asked for.
TEST_P(SignConventionTest, AnOptimisedDesignHasTheGradientAskedFor) {
  const std::string dir = Scratch();
  const std::string mechanism = WriteCorner(GetParam(), dir);
  const CsvTable design = Analyze(mechanism, dir + "/design.csv");
  const std::vector<double>& travel = *design.Find("travel_mm");
  for (const char* name : {"camber", "toe"}) {
    const Criterion& criterion = *FindCriterion(name);
    const double before = Slope(travel, *design.Find(criterion.channel));
    // 0.005 deg/mm away from the design's, towards zero's other side where the design has one.
    const double rate = before + (before > 0.0 ? -0.005 : 0.005);
    char gradient[96];
    std::snprintf(gradient, sizeof gradient, "%s=%.17g", name, rate);
    std::string free;
    for (const Criterion& other : PaperCriteria()) {
      if (other.name == criterion.name) continue;
      if (!free.empty()) free += ',';
      free.append(other.name);
    }
    const std::string out = dir + "/optimized.yaml";
    const auto r = RunCli("optimize " + mechanism + " --gradient " + gradient + " --free " + free +
                              " --solver ceres --quiet --out " + out,
                          dir);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.stderr_text;
    const CsvTable result = Analyze(out, dir + "/optimized.csv");
    const double after = Slope(*result.Find("travel_mm"), *result.Find(criterion.channel));
    EXPECT_LT(std::abs(after - rate), 0.5 * std::abs(before - rate))
        << name << ": asked " << rate << ", design " << before << ", result " << after;
  }
}

std::vector<Corner> Corners() {
  std::vector<Corner> corners;
  for (const std::string& file : testing::ExampleFiles()) {
    corners.push_back({file, false});
    corners.push_back({file, true});
  }
  return corners;
}

INSTANTIATE_TEST_SUITE_P(Examples, MirrorTest, ::testing::ValuesIn(testing::AnalysisExampleFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });
INSTANTIATE_TEST_SUITE_P(Examples, SignConventionTest, ::testing::ValuesIn(Corners()),
                         [](const ::testing::TestParamInfo<Corner>& info) {
                           std::string name = info.param.file.substr(0, info.param.file.find('.'));
                           return name + (info.param.right ? "_right" : "_left");
                         });

}  // namespace
}  // namespace suspopt
