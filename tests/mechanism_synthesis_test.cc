#include "problems/mechanism_synthesis.h"

#include <gtest/gtest.h>

#include <sstream>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Distance of point p from the line through a and b.
double DistanceFromLine(const Vec3& p, const Vec3& a, const Vec3& b) {
  return (p - a).cross((b - a).normalized()).norm();
}

struct RoundTripCase {
  std::string file;
  std::string solver;
};

void PrintTo(const RoundTripCase& c, std::ostream* os) { *os << c.file << "/" << c.solver; }

class RoundTripTest : public ::testing::TestWithParam<RoundTripCase> {};

// Impose the mechanism's own trajectory (all q = 1) and start every fit 20 mm away: the fits
// recover spherical joints exactly and revolute joints on their axis, and the synthesized
// mechanism reproduces the original curves.
TEST_P(RoundTripTest, RecoversTheMechanism) {
  const Mechanism mechanism = testing::LoadExample(GetParam().file);
  SynthesisOptions options;
  options.scale = ScaleCoefficients{1.0, 1.0, 1.0, 1.0, {}, 1.0};
  options.start_offset_mm = 20.0;
  const auto solver = MakeSolver(GetParam().solver);
  const SynthesisResult result = Synthesize(mechanism, *solver, options);
  ASSERT_TRUE(result.ok()) << result.message;
  for (std::size_t j = 0; j < result.joints.size(); ++j) {
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const Link& link = mechanism.links()[static_cast<std::size_t>(info.link)];
    const Vec3& found = result.joints[j].result;
    const FitOutcome& fit = result.fits[j];
    if (link.chassis.size() == 2) {
      // RS/RR: any point of the revolute axis is the same joint.
      EXPECT_LT(DistanceFromLine(found, link.chassis[0].position, link.chassis[1].position), 1e-6)
          << info.id;
      EXPECT_GT((found - info.position).norm(), 1.0) << info.id << ": the start was 20 mm away";
    } else if (fit.frozen.empty()) {
      EXPECT_LT((found - info.position).norm(), 1e-6) << info.id;
    } else {
      // A spherical joint whose carrier point moves on a circle (trailing_arm_rear's toe link
      // ends on the arm's pivot axis; the parallelogram translates the carrier on circles): every
      // point of the circle's axis is an equivalent solution, and the fit found that axis.
      ASSERT_EQ(fit.frozen.size(), 1u) << info.id;
      EXPECT_LT(DistanceFromLine(found, info.position, info.position + fit.frozen[0]), 1e-6)
          << info.id;
    }
  }
  ASSERT_EQ(result.achieved.size(), result.initial.size());
  for (std::size_t i = 0; i < result.achieved.size(); ++i) {
    EXPECT_NEAR(result.achieved.dE[i], result.initial.dE[i], 1e-6);
    EXPECT_NEAR(result.achieved.dL[i], result.initial.dL[i], 1e-6);
    EXPECT_NEAR(result.achieved.d_delta[i] * kDegPerRad, result.initial.d_delta[i] * kDegPerRad,
                1e-6);
    EXPECT_NEAR(result.achieved.d_gamma[i] * kDegPerRad, result.initial.d_gamma[i] * kDegPerRad,
                1e-6);
  }
  for (const CriterionOutcome& c : result.criteria) EXPECT_LT(c.max_deviation, 1e-6) << c.name;
}

std::vector<RoundTripCase> RoundTripCases() {
  std::vector<RoundTripCase> cases;
  for (const std::string& file : testing::ExampleFiles()) {
    for (const char* solver : {"lls", "ceres"}) cases.push_back({file, solver});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Examples, RoundTripTest, ::testing::ValuesIn(RoundTripCases()));

// The strut's top mount is a linear fit (the point closest to the carrier-fixed axis lines of the
// imposed poses): every solver recovers it from 20 mm off, the envelope enforced where it can be.
// synthesize --scale: the paper's four replaced, the block's caster kept; without a block, caster
// is not imposed.
TEST(MechanismSynthesisTest, WithPaperScalesKeepsTheBlocksCaster) {
  MechanismDescription description =
      testing::LoadExample("double_wishbone_front.yaml").description();
  SynthesisDescription block;
  block.scales.emplace_back("caster", 0.25);
  description.synthesis = block;
  const ScaleCoefficients scale = WithPaperScales(Mechanism(description), {0.1, 0.2, 0.3, 0.4});
  EXPECT_EQ(scale.Of("track"), 0.1);
  EXPECT_EQ(scale.Of("wheelbase"), 0.2);
  EXPECT_EQ(scale.Of("camber"), 0.3);
  EXPECT_EQ(scale.Of("toe"), 0.4);
  EXPECT_EQ(scale.steering, "caster");
  EXPECT_EQ(scale.q_steering, 0.25);
  description.synthesis.reset();
  const ScaleCoefficients bare = WithPaperScales(Mechanism(description), {0.1, 0.2, 0.3, 0.4});
  EXPECT_EQ(bare.steering, "");
  EXPECT_EQ(bare.Of("toe"), 0.4);
}

TEST(MechanismSynthesisTest, StrutTopMountIsRecoveredByEverySolver) {
  const Mechanism mechanism = testing::LoadExample("mcpherson_front.yaml");
  SynthesisOptions options;
  options.scale = ScaleCoefficients{1.0, 1.0, 1.0, 1.0, {}, 1.0};
  options.start_offset_mm = 20.0;
  const int top = mechanism.FindChassisJoint("strut.top");
  ASSERT_GE(top, 0);
  for (const char* name : {"lls", "ceres", "ipopt"}) {
    const SynthesisResult result = Synthesize(mechanism, *MakeSolver(name), options);
    const auto j = static_cast<std::size_t>(top);
    EXPECT_TRUE(result.fits[j].summary.converged()) << name << ": " << result.message;
    EXPECT_LT((result.joints[j].result - mechanism.chassis_joints()[j].position).norm(), 1e-6)
        << name;
    EXPECT_LT(result.fits[j].rms_residual_mm, 1e-9) << name;
  }
}

class PaperCaseTest : public ::testing::TestWithParam<std::string> {};

// The paper's q on the paper's case: every solver converges, improves every criterion, and ipopt
// keeps every joint inside its envelope.
TEST_P(PaperCaseTest, ImprovesEveryCriterion) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const auto solver = MakeSolver(GetParam());
  const SynthesisResult result = Synthesize(mechanism, *solver, {});
  ASSERT_TRUE(result.ok()) << result.status << ": " << result.message;
  EXPECT_DOUBLE_EQ(result.scale.track, 0.5);
  EXPECT_DOUBLE_EQ(result.scale.toe, 0.05);
  ASSERT_EQ(result.achieved.size(), 161u);
  for (const CriterionOutcome& c : result.criteria) {
    EXPECT_LT(c.achieved_max, c.initial_max) << c.name;
    EXPECT_GT(c.initial_max, 0.0) << c.name;
  }
  for (const FitOutcome& fit : result.fits) {
    EXPECT_TRUE(fit.summary.converged()) << fit.summary.BriefReport();
    EXPECT_GT(fit.singular_values(0), 0.0);
  }
  for (const JointOutcome& joint : result.joints) {
    EXPECT_LE(joint.moved_mm, 200.0 * std::sqrt(3.0) + 1e-6) << joint.id << ": guarded";
    if (GetParam() == "ipopt") {
      EXPECT_TRUE(joint.envelope_enforced) << joint.id;
      EXPECT_LE(joint.envelope_violation_mm, 1e-6) << joint.id;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, PaperCaseTest, ::testing::Values("lls", "ceres", "ipopt"));

// docs/synthesis.md "Conditioning": the toe-link fit is badly conditioned (σ3/σ1 ~ 1e-5) and the RS
// fits rank-deficient along the revolute axis; unguarded, the linearized least squares puts a joint
// metres away.
TEST(MechanismSynthesisTest, ConditioningIsReportedAndGuarded) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const auto lls = MakeSolver("lls");
  const SynthesisResult guarded = Synthesize(mechanism, *lls, {});
  ASSERT_EQ(guarded.fits.size(), 5u);
  const FitOutcome& toe = guarded.fits[2];
  ASSERT_EQ(toe.joint, "toe_link.inner");
  EXPECT_LT(toe.singular_values(2) / toe.singular_values(0), 1e-4);
  EXPECT_EQ(toe.frozen_directions, 0);
  EXPECT_TRUE(toe.at_move_limit);
  EXPECT_EQ(guarded.fits[0].frozen_directions, 1);  // lower_arm.rear: the revolute axis
  ASSERT_TRUE(guarded.fits[0].revolute_axis.has_value());
  EXPECT_GT(std::abs(guarded.fits[0].revolute_axis->x()), 0.99);  // the arm's axis runs fore-aft
  for (const JointOutcome& joint : guarded.joints) EXPECT_LE(joint.moved_mm, 200.0 + 1e-6);

  SynthesisOptions unguarded_options;
  unguarded_options.guarded = false;
  const SynthesisResult unguarded = Synthesize(mechanism, *lls, unguarded_options);
  double farthest = 0.0;
  for (const JointOutcome& joint : unguarded.joints) farthest = std::max(farthest, joint.moved_mm);
  EXPECT_GT(farthest, 1000.0);
}

TEST(MechanismSynthesisTest, SynthesizedFileLoadsAndReproducesTheAchievedCurves) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const SynthesisResult result = Synthesize(mechanism, *MakeSolver("ipopt"), {});
  ASSERT_TRUE(result.ok());
  std::ostringstream text;
  WriteMechanismFile(result.synthesized, text);
  const Mechanism reloaded = ParseMechanism(text.str(), "synthesized.yaml");
  SweepData sweep(TravelGrid::FromRange(reloaded.description().travel));
  RunSweep(reloaded, {}, sweep);
  ASSERT_TRUE(sweep.complete());
  const KinematicCurves curves = ComputeKinematicCurves(reloaded, sweep);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    EXPECT_NEAR(curves.dE[i], result.achieved.dE[i], 1e-7);
    EXPECT_NEAR(curves.d_gamma[i], result.achieved.d_gamma[i], 1e-9);
  }
  // The envelopes stay where they were (explicit boxes around the initial joints).
  for (std::size_t j = 0; j < reloaded.chassis_joints().size(); ++j) {
    EXPECT_LT(
        (reloaded.chassis_joints()[j].envelope.min - mechanism.chassis_joints()[j].envelope.min)
            .norm(),
        1e-9);
  }
}

TEST(MechanismSynthesisTest, IterationLimitIsAFailedFit) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const SynthesisResult result = Synthesize(mechanism, *MakeSolver("ceres", {1}), {});
  EXPECT_EQ(result.status, "fit_failed");
  EXPECT_NE(result.message.find("iteration_limit"), std::string::npos) << result.message;
}

// Caster as a fifth criterion: imposed through the rotation about the spin axis, reported with
// the paper's four, and reduced as asked.
TEST(MechanismSynthesisTest, CasterIsASynthesisCriterion) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  SynthesisOptions options;
  options.scale = ScaleCoefficients{0.5, 0.5, 0.5, 0.3, "caster", 0.3};
  const SynthesisResult result = Synthesize(mechanism, *MakeSolver("lls"), options);
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.criteria.size(), 5u);
  const CriterionOutcome& caster = result.criteria.back();
  EXPECT_EQ(caster.name, "caster");
  EXPECT_EQ(caster.unit, "deg");
  EXPECT_NEAR(caster.imposed_max, 0.3 * caster.initial_max, 1e-9);
  EXPECT_GT(caster.initial_max, 1.0);
  EXPECT_LT(caster.achieved_max, 0.5 * caster.initial_max);
  EXPECT_EQ(ToJson(result)["criteria"].count("caster"), 1u);
}

// kpi (and scrub_radius) follow the camber in the per-joint synthesis: refused, with the reason.
TEST(MechanismSynthesisTest, KpiIsRefusedPerJoint) {
  std::string text = testing::ReadFile(testing::ExamplePath("mcpherson_front.yaml"));
  text.replace(text.find("toe: 0.2}"), 9, "toe: 0.2, kpi: 0.5}");
  const Mechanism mechanism = ParseMechanism(text, "kpi.yaml");
  try {
    Synthesize(mechanism, *MakeSolver("lls"), {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("can impose caster but not kpi"), std::string::npos)
        << e.what();
  }
}

TEST(MechanismSynthesisTest, MissingSynthesisBlockIsAnInputError) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  EXPECT_THROW(Synthesize(mechanism, *MakeSolver("lls"), {}), InputError);
}

}  // namespace
}  // namespace suspopt
