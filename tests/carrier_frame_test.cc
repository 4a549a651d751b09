#include "core/kinematics/carrier_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "test_support.h"

namespace suspopt {
namespace {

// A proper rigid motion: rotation by 0.3 rad about a skew axis and a translation.
CarrierPose Moved(const CarrierPose& pose, const Eigen::Isometry3d& motion) {
  return {motion * pose.g, motion * pose.gs, motion * pose.gd};
}

Eigen::Isometry3d SomeMotion() {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.rotate(Eigen::AngleAxisd(0.3, Vec3(1.0, -2.0, 0.5).normalized()));
  motion.pretranslate(Vec3(12.0, -40.0, 75.0));
  return motion;
}

TEST(CarrierFrameTest, FrameOfEquation6) {
  const CarrierPose pose{{1.0, 560.0, -90.0}, {0.0, 600.0, 0.0}, {0.0, 560.0, 0.0}};
  const CarrierFrame frame(pose);
  const Mat3& r = frame.rotation();
  EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  // P lies on the axis G_s G_d and P G is normal to it.
  const Vec3 axis = (pose.gs - pose.gd).normalized();
  EXPECT_LT((frame.origin() - pose.gd).cross(axis).norm(), 1e-12);
  EXPECT_NEAR((pose.g - frame.origin()).dot(axis), 0.0, 1e-12);
  EXPECT_LT((r.col(1) - axis).norm(), 1e-15);
  // G_s, G_d, G have local coordinates (0, y, 0), (0, y, 0), (0, 0, z) as in the paper.
  EXPECT_NEAR(frame.ToLocal(pose.gs).x(), 0.0, 1e-12);
  EXPECT_NEAR(frame.ToLocal(pose.gs).z(), 0.0, 1e-12);
  EXPECT_NEAR(frame.ToLocal(pose.g).x(), 0.0, 1e-12);
  EXPECT_NEAR(frame.ToLocal(pose.g).y(), 0.0, 1e-12);
}

TEST(CarrierFrameTest, LocalCoordinatesAndTriadCoordinatesFollowARigidMotion) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const CarrierPose design = mechanism.design_pose();
  const CarrierPose moved = Moved(design, SomeMotion());
  const CarrierFrame frame(moved);
  for (std::size_t i = 0; i < mechanism.carrier_points().size(); ++i) {
    const Vec3 expected = SomeMotion() * mechanism.carrier_points()[i].position;
    const int index = static_cast<int>(i);
    EXPECT_LT((frame.ToGlobal(mechanism.carrier_local(index)) - expected).norm(), 1e-11);
    EXPECT_LT((PointFromTriad(moved, mechanism.carrier_triad(index)) - expected).norm(), 1e-11);
  }
}

TEST(CarrierFrameTest, CoincidentAxisPointsAreRejected) {
  const CarrierPose pose{{0.0, 600.0, -90.0}, {0.0, 600.0, 0.0}, {0.0, 600.0, 0.0}};
  EXPECT_THROW(CarrierFrame{pose}, InputError);
}

TEST(CarrierFrameTest, GOnTheAxisIsRejected) {
  const CarrierPose pose{{0.0, 580.0, 0.0}, {0.0, 600.0, 0.0}, {0.0, 560.0, 0.0}};
  EXPECT_THROW(CarrierFrame{pose}, InputError);
}

}  // namespace
}  // namespace suspopt
