// Which way the mechanism file's +X and +Y point (docs/conventions.md "Frames and units").
#pragma once

#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

enum class LongitudinalAxis { kForward, kRearward };
enum class LateralAxis { kLeft, kRight };

// The global frame OXYZ attached to the car body; +Z is always up. Only the two right-handed
// conventions {x: forward, y: left} (ISO 8855) and {x: rearward, y: right} exist.
struct FrameConvention {
  LongitudinalAxis x = LongitudinalAxis::kForward;
  LateralAxis y = LateralAxis::kLeft;

  // Builds a convention from the file's words; throws InputError (with `key`) for an unknown word
  // or a left-handed combination.
  static FrameConvention Parse(std::string_view x_word, std::string_view y_word,
                               const std::string& key = "frame");

  // Unit vectors of the car's forward and left directions, in global coordinates.
  Vec3 Forward() const { return Vec3(x == LongitudinalAxis::kForward ? 1.0 : -1.0, 0.0, 0.0); }
  Vec3 Left() const { return Vec3(0.0, y == LateralAxis::kLeft ? 1.0 : -1.0, 0.0); }
  static Vec3 Up() { return Vec3::UnitZ(); }

  std::string_view XWord() const {
    return x == LongitudinalAxis::kForward ? "forward" : "rearward";
  }
  std::string_view YWord() const { return y == LateralAxis::kLeft ? "left" : "right"; }
};

}  // namespace suspopt
