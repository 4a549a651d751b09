// Fixed-size geometry types and unit conversions shared by the model, analysis and synthesis.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace suspopt {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// A point or vector in scalar type T: double, or a Jet for derivatives.
template <typename T>
using Vec3Of = Eigen::Matrix<T, 3, 1>;

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Points closer than this, mm, are one point: a link or an axis through them is undefined.
inline constexpr double kCoincidentMm = 1e-3;

}  // namespace suspopt
