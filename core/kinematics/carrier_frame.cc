#include "core/kinematics/carrier_frame.h"

#include <Eigen/LU>

#include "core/common/error.h"

namespace suspopt {

CarrierFrame::CarrierFrame(const CarrierPose& pose) {
  const Vec3 axis = pose.gs - pose.gd;
  const double axis_length = axis.norm();
  if (!(axis_length > kMinSeparationMm)) {
    throw InputError(
        "carrier points G_s and G_d coincide: the reference point projects onto the "
        "wheel centre along the spin axis; choose another reference_point");
  }
  const Vec3 yp = axis / axis_length;
  // Eq. 6: P on the line G_s G_d with (P − G) · (G_d − G_s) = 0.
  origin_ = pose.gd + (pose.g - pose.gd).dot(yp) * yp;
  const Vec3 to_g = pose.g - origin_;
  const double height = to_g.norm();
  if (!(height > kMinSeparationMm)) {
    throw InputError(
        "carrier point G lies on the spin axis: the reference point is level with the "
        "wheel axis; choose another reference_point");
  }
  const Vec3 zp = to_g / height;
  rotation_.col(0) = yp.cross(zp);
  rotation_.col(1) = yp;
  rotation_.col(2) = zp;
}

Vec3 TriadCoordinates(const CarrierPose& pose, const Vec3& point) {
  const Vec3 e1 = pose.gd - pose.gs;
  const Vec3 e2 = pose.g - pose.gs;
  Mat3 basis;
  basis << e1, e2, e1.cross(e2);
  return basis.partialPivLu().solve(point - pose.gs);
}

}  // namespace suspopt
