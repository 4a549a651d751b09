// Link kinds live in one registry (docs/library.md "Link kinds"): this test adds a link kind and a
// constraint kind of its own, in this file only, and the file reader, the writer, the Newton sweep,
// the implicit-function derivatives and the pose sensitivities handle them like the built-in ones
// (checked against the plane's geometry and central differences, not against the kind's own
// formulas); the per-joint synthesis, which has no fit for them, refuses with one line.
#include "core/kinematics/link_kind.h"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/newton_sweep.h"
#include "core/kinematics/pose_sensitivity.h"
#include "problems/mechanism_synthesis.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

// A carrier point sliding in a plane fixed in the chassis, the plane through the carrier point at
// design M₀ normal to the line from the chassis joint C: a toe link of infinite length. With
// n = (M₀ − C) / L, L = |M₀ − C|, the equation is F = n · (M − C) − L, defined at design so that
// it moves and turns with its joint.
class PointInPlane final : public UserConstraintKind {
 public:
  double Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m, const Vec3& chassis,
                  PoseRow* row) const override {
    if (row != nullptr) {
      // M = G_s + α e1 + β e2 + γ e1 × e2: ∂F/∂e1 = α n + γ e2 × n, ∂F/∂e2 = β n + γ n × e1.
      row->gd = t.x() * normal_ + t.z() * triad.e2.cross(normal_);
      row->g = t.y() * normal_ + t.z() * normal_.cross(triad.e1);
      row->gs = normal_ - row->gd - row->g;
    }
    return normal_.dot(m - chassis) - length_;
  }
  double DriverTerm(const PoseTriad&, const Vec3&, const Vec3&,
                    const Vec3& direction) const override {
    return -normal_.dot(direction);
  }
  double Curvature(const PoseTriad&, const TriadMotion& motion, const Vec3& t, const Vec3&,
                   const Vec3&) const override {
    return t.z() * normal_.dot(motion.a3);  // d²M = γ d²(e1 × e2); the plane does not move
  }
  Vec3 JointDerivative(const JointContext& at) const override {
    // ∂n/∂C = −(I − n nᵀ) / L and ∂L/∂C = −n, so ∂F/∂C = −(I − n nᵀ)(M − C) / L.
    const Vec3 w = at.point - at.chassis;
    return -(w - normal_ * normal_.dot(w)) / length_;
  }
  std::shared_ptr<const UserConstraintKind> Placed(const ConstraintPlacement& at) const override {
    const Vec3 d = at.point - at.chassis;
    if (d.norm() < 1e-3) {
      throw InputError("link '" + std::string(at.link) + "' has no plane: carrier point '" +
                           std::string(at.carrier_point) + "' is at its joint '" +
                           std::string(at.joint) + "'",
                       "links." + std::string(at.link));
    }
    auto placed = std::make_shared<PointInPlane>();
    placed->normal_ = d.normalized();
    placed->length_ = d.norm();
    return placed;
  }

 private:
  Vec3 normal_ = Vec3::UnitX();
  double length_ = 1.0;
};

// The link kind: one chassis joint, one carrier point, one equation.
class PlanarSlider final : public LinkKind {
 public:
  std::string_view name() const override { return "test-slider"; }
  int chassis_joint_count() const override { return 1; }
  int carrier_point_count() const override { return 1; }
  int constraint_count() const override { return 1; }
  void AppendConstraints(std::span<const int> joints, std::span<const int> points,
                         std::vector<PositionConstraint>* out) const override {
    out->push_back(
        PositionConstraint{.kind = UserConstraint{.kind = std::make_shared<PointInPlane>()},
                           .carrier_point = points[0],
                           .chassis_joint = joints[0]});
  }
  LinkBody body() const override { return LinkBody::kNone; }
};

void RegisterOnce() {
  static const bool registered = [] {
    LinkKindRegistry::Global().Add(std::make_shared<PlanarSlider>());
    return true;
  }();
  (void)registered;
}

// The paper's case with its toe link replaced by the slider, and a rack on the slider's joint.
std::string SliderText(const std::string& inner = "[-146.39, 300.0, -40.14]") {
  std::string text = testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml"));
  const std::string toe = "    type: SS\n    chassis: {inner: [-146.39, 300.0, -40.14]}";
  const std::size_t at = text.find(toe);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, toe.size(), "    type: test-slider\n    chassis: {inner: " + inner + "}");
  return text +
         "steering: {joint: toe_link.inner, direction: [0.0, 1.0, 0.0],"
         " travel: {from: -10.0, to: 10.0, step: 1.0}}\n";
}

Eigen::Matrix<double, 9, 1> AsVector(const CarrierPose& p) {
  Eigen::Matrix<double, 9, 1> v;
  v << p.g, p.gs, p.gd;
  return v;
}

TEST(LinkKindTest, TheBuiltInKindsAreRegistered) {
  const LinkKindRegistry& registry = LinkKindRegistry::Global();
  for (const char* name : {"SS", "RS", "SR", "RR", "strut"}) {
    ASSERT_NE(registry.Find(name), nullptr) << name;
    EXPECT_EQ(registry.Find(name)->name(), name);
  }
  EXPECT_EQ(registry.Find("RR")->constraint_count(), 4);
  EXPECT_EQ(registry.Find("strut")->constraint_count(), 2);
  EXPECT_EQ(registry.Find("RS")->steering_role(), SteeringRole::kBallJoint);
  EXPECT_EQ(registry.Find("strut")->steering_role(), SteeringRole::kTopMount);
  EXPECT_EQ(registry.Find("SS")->body(), LinkBody::kSpinsOnAxis);
  EXPECT_EQ(registry.Find("sp"), nullptr);
  EXPECT_EQ(registry.NameList().rfind("SS, RS, SR, RR", 0), 0u) << registry.NameList();
}

TEST(LinkKindTest, AddRefusesWhatCannotBeAKind) {
  LinkKindRegistry& registry = LinkKindRegistry::Global();
  EXPECT_THROW(registry.Add(nullptr), std::invalid_argument);
  struct Named : LinkKind {
    std::string label;
    int constraints = 1;
    std::string_view name() const override { return label; }
    int chassis_joint_count() const override { return 1; }
    int carrier_point_count() const override { return 1; }
    int constraint_count() const override { return constraints; }
    void AppendConstraints(std::span<const int>, std::span<const int>,
                           std::vector<PositionConstraint>*) const override {}
  };
  const auto kind = [](std::string label, int constraints) {
    auto k = std::make_shared<Named>();
    k->label = std::move(label);
    k->constraints = constraints;
    return k;
  };
  EXPECT_THROW(registry.Add(kind("SS", 1)), std::invalid_argument);    // registered
  EXPECT_THROW(registry.Add(kind("a.b", 1)), std::invalid_argument);   // not a part name
  EXPECT_THROW(registry.Add(kind("", 1)), std::invalid_argument);      // empty
  EXPECT_THROW(registry.Add(kind("six", 6)), std::invalid_argument);   // > 5 equations
  EXPECT_THROW(registry.Add(kind("none", 0)), std::invalid_argument);  // no equation
  EXPECT_EQ(registry.Find("six"), nullptr);
}

// The file names the kind; the writer writes it back; the reader's error lists it.
TEST(LinkKindTest, AKindOfThisTestIsReadAndWritten) {
  RegisterOnce();
  const Mechanism mechanism = ParseMechanism(SliderText(), "slider.yaml");
  ASSERT_EQ(mechanism.links()[1].type(), "test-slider");
  std::ostringstream out;
  WriteMechanismFile(mechanism.description(), out);
  const Mechanism again = ParseMechanism(out.str(), "written.yaml");
  EXPECT_EQ(again.links()[1].type(), "test-slider");
  try {
    std::string text = SliderText();
    text.replace(text.find("test-slider"), 11, "test-slide");
    ParseMechanism(text, "typo.yaml");
    FAIL() << "an unknown type was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("or test-slider)"), std::string::npos) << e.what();
  }
}

// The sliding point stays in its plane over the whole travel (the plane's own geometry, not the
// kind's residual); the mechanism differs from the toe-link one (its toe curve is another).
TEST(LinkKindTest, TheSweepKeepsTheSlidingPointInItsPlane) {
  RegisterOnce();
  const Mechanism mechanism = ParseMechanism(SliderText(), "slider.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, testing::TightNewtonOptions(), sweep);
  ASSERT_TRUE(sweep.complete()) << sweep.Describe();
  const Vec3 c(-146.39, 300.0, -40.14);
  const Vec3 m0(-70.0, 565.0, -45.0);
  const Vec3 n = (m0 - c).normalized();
  const int point = mechanism.FindCarrierPoint("toe_link_outer");
  const Vec3 triad = mechanism.constraints()[2].triad;
  ASSERT_EQ(mechanism.constraints()[2].carrier_point, point);
  double worst = 0.0, moved = 0.0;
  for (const CarrierPose& pose : sweep.poses) {
    const Vec3 m = PointFromTriad(pose, triad);
    worst = std::max(worst, std::abs(n.dot(m - m0)));
    moved = std::max(moved, (m - m0).norm());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 10.0);  // it does travel, within the plane
}

// d pose / d travel, d² pose / d travel² and d pose / d rack (the kind's Jacobian row, curvature
// and driver term) against central differences of solved positions, h = 1e-3 mm: truncation
// ~1e-7 for the second difference, the rest ~1e-9.
TEST(LinkKindTest, ItsDerivativesMatchCentralDifferences) {
  RegisterOnce();
  const Mechanism mechanism = ParseMechanism(SliderText(), "slider.yaml");
  const NewtonOptions tight = testing::TightNewtonOptions();
  constexpr double h = 1e-3;
  ASSERT_EQ(mechanism.drivers().size(), 1u);
  for (const double travel : {-60.0, 0.0, 45.0}) {
    for (const double rack : {0.0, 6.0}) {
      const double z = mechanism.design_pose().gs.z() + travel;
      const DriverValues inputs = mechanism.RackAt(rack);
      CarrierPose pose = mechanism.design_pose();
      PoseDerivatives exact;
      ASSERT_EQ(SolvePosition(mechanism, z, tight, &pose, &exact, inputs).status,
                PositionStatus::kConverged);
      const auto solved = [&](double dz, double drack) {
        CarrierPose p = pose;
        EXPECT_EQ(
            SolvePosition(mechanism, z + dz, tight, &p, nullptr, mechanism.RackAt(rack + drack))
                .status,
            PositionStatus::kConverged);
        return AsVector(p);
      };
      const Eigen::Matrix<double, 9, 1> up = solved(h, 0.0), down = solved(-h, 0.0);
      const Eigen::Matrix<double, 9, 1> velocity = (up - down) / (2.0 * h);
      const Eigen::Matrix<double, 9, 1> acceleration = (up - 2.0 * AsVector(pose) + down) / (h * h);
      const Eigen::Matrix<double, 9, 1> rack_velocity =
          (solved(0.0, h) - solved(0.0, -h)) / (2.0 * h);
      EXPECT_LT((AsVector(exact.velocity) - velocity).cwiseAbs().maxCoeff(), 1e-7) << travel;
      EXPECT_LT((AsVector(exact.acceleration) - acceleration).cwiseAbs().maxCoeff(), 1e-4)
          << travel;
      EXPECT_LT((AsVector(exact.driver_velocity[0]) - rack_velocity).cwiseAbs().maxCoeff(), 1e-7)
          << travel << " rack " << rack;
      EXPECT_GT(AsVector(exact.driver_velocity[0]).cwiseAbs().maxCoeff(), 0.1);
    }
  }
}

// ∂pose/∂(the slider's joint) with the plane defined at design (the kind's JointDerivative and
// its placement) against the mechanism re-read with the joint moved by ± h and re-solved.
TEST(LinkKindTest, ItsJointSensitivityMatchesCentralDifferences) {
  RegisterOnce();
  const Mechanism mechanism = ParseMechanism(SliderText(), "slider.yaml");
  const NewtonOptions tight = testing::TightNewtonOptions();
  const int joint = mechanism.FindChassisJoint("toe_link.inner");
  ASSERT_GE(joint, 0);
  constexpr double h = 1e-3;
  for (const double travel : {-50.0, 30.0}) {
    const double z = mechanism.design_pose().gs.z() + travel;
    CarrierPose pose = mechanism.design_pose();
    ASSERT_EQ(SolvePosition(mechanism, z, tight, &pose).status, PositionStatus::kConverged);
    const Eigen::Matrix<double, 9, 3> exact = PoseSensitivity(mechanism, pose, joint);
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Matrix<double, 9, 1> sides[2];
      for (const int side : {0, 1}) {
        Mechanism moved = mechanism;
        std::vector<Vec3> joints;
        for (const ChassisJointInfo& info : mechanism.chassis_joints()) {
          joints.push_back(info.position);
        }
        joints[static_cast<std::size_t>(joint)] += (side == 0 ? h : -h) * Vec3::Unit(axis);
        moved.SetChassisJoints(joints);
        CarrierPose p = pose;
        ASSERT_EQ(SolvePosition(moved, z, tight, &p).status, PositionStatus::kConverged);
        sides[side] = AsVector(p);
      }
      const Eigen::Matrix<double, 9, 1> difference = (sides[0] - sides[1]) / (2.0 * h);
      EXPECT_LT((exact.col(axis) - difference).cwiseAbs().maxCoeff(), 1e-7)
          << "travel " << travel << " axis " << axis;
    }
    EXPECT_GT(exact.cwiseAbs().maxCoeff(), 0.01);  // the joint does move the pose
  }
}

// What the kind refuses comes as the reader's one line; the synthesis has no fit for it.
TEST(LinkKindTest, ItsRefusalsAreOneLine) {
  RegisterOnce();
  try {
    // The joint at the carrier point: no normal.
    ParseMechanism(SliderText("[-70.0, 565.0, -45.0]"), "on_axis.yaml");
    FAIL() << "a slider without a plane was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("on_axis.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(
        std::string(e.what()).find("has no plane: carrier point 'toe_link_outer' is at its joint"),
        std::string::npos)
        << e.what();
  }
  const Mechanism mechanism = ParseMechanism(SliderText(), "slider.yaml");
  const auto solver = MakeSolver("lls");
  try {
    Synthesize(mechanism, *solver, {});
    FAIL() << "the synthesis fitted a joint it has no fit for";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "no fit for joint 'toe_link.inner' of test-slider link 'toe_link'"),
              std::string::npos)
        << e.what();
  }
}

// A kind that appends equations on another link's joint, or a UserConstraint without its kind,
// is a programming error of the kind's author: std::logic_error, not a mechanism.
TEST(LinkKindTest, AKindBreakingItsContractIsALogicError) {
  struct Broken final : LinkKind {
    bool foreign_joint = true;
    std::string label;
    std::string_view name() const override { return label; }
    int chassis_joint_count() const override { return 1; }
    int carrier_point_count() const override { return 1; }
    int constraint_count() const override { return 1; }
    void AppendConstraints(std::span<const int> joints, std::span<const int> points,
                           std::vector<PositionConstraint>* out) const override {
      if (foreign_joint) {
        out->push_back(PositionConstraint{.kind = DistanceConstraint{},
                                          .carrier_point = points[0],
                                          .chassis_joint = joints[0] + 1});
      } else {
        out->push_back(PositionConstraint{
            .kind = UserConstraint{}, .carrier_point = points[0], .chassis_joint = joints[0]});
      }
    }
  };
  static const bool registered = [] {
    for (const bool foreign : {true, false}) {
      auto kind = std::make_shared<Broken>();
      kind->foreign_joint = foreign;
      kind->label = foreign ? "test-foreign" : "test-kindless";
      LinkKindRegistry::Global().Add(std::move(kind));
    }
    return true;
  }();
  ASSERT_TRUE(registered);
  for (const char* type : {"test-foreign", "test-kindless"}) {
    std::string text = testing::ReadFile(testing::ExamplePath("paper_3link_rear.yaml"));
    text.replace(text.find("type: SS"), 8, std::string("type: ") + type);
    EXPECT_THROW(ParseMechanism(text, "broken.yaml"), std::logic_error) << type;
  }
}

}  // namespace
}  // namespace suspopt
