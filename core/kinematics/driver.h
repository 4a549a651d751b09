// What drives a mechanism besides its wheel travel (docs/library.md "Drivers"). The wheel travel
// is the carrier's own coordinate Z_Gs, the driver column of the carrier's Jacobian; every other
// driver moves chassis joints along a fixed direction by its value, and so enters the position
// equations of the constraints on those joints: a steering rack moves the track rod's inner joint
// (an axle's shared rack both). A mechanism lists its drivers (Mechanism::drivers()), a position
// gives each a value (DriverValues), and each constraint on a driven joint knows its driver.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/kinematics/geometry.h"

namespace suspopt {

// A mechanism has at most this many drivers besides the travel: the values live on the stack.
inline constexpr int kMaxDrivers = 4;

enum class DriverKind {
  kRack,  // a steering rack: its chassis joints move along its direction by its value (mm)
};

struct Driver {
  DriverKind kind = DriverKind::kRack;
  std::string name;                // its value's column stem: "rack" (rack_mm)
  std::vector<int> joints;         // the chassis joints it moves (Mechanism::chassis_joints())
  Vec3 direction = Vec3::UnitY();  // unit: a joint it moves is at design + value · direction
};

// One position's value of each driver, in Mechanism::drivers() order (mm). A driver without a
// value (beyond size()) is at 0, its design position. Fixed capacity: the Newton sweep's hot
// loop allocates nothing.
class DriverValues {
 public:
  DriverValues() = default;
  // `count` (≤ kMaxDrivers) drivers, each at 0.
  explicit DriverValues(int count) : size_(count) {}

  int size() const { return size_; }
  double operator[](int driver) const {
    return driver >= 0 && driver < size_ ? values_[static_cast<std::size_t>(driver)] : 0.0;
  }
  // Sets the value of `driver`, the values up to it given (those not set before at 0). Throws
  // std::out_of_range for a driver outside [0, kMaxDrivers).
  void Set(int driver, double value) {
    if (driver < 0 || driver >= kMaxDrivers)
      throw std::out_of_range("DriverValues: no such driver");
    values_[static_cast<std::size_t>(driver)] = value;
    if (driver >= size_) size_ = driver + 1;
  }

 private:
  std::array<double, kMaxDrivers> values_{};
  int size_ = 0;
};

}  // namespace suspopt
