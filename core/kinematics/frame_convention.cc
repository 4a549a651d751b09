#include "core/kinematics/frame_convention.h"

#include "core/common/error.h"

namespace suspopt {

FrameConvention FrameConvention::Parse(std::string_view x_word, std::string_view y_word,
                                       const std::string& key) {
  FrameConvention frame;
  if (x_word == "forward") {
    frame.x = LongitudinalAxis::kForward;
  } else if (x_word == "rearward") {
    frame.x = LongitudinalAxis::kRearward;
  } else {
    throw InputError("frame.x must be 'forward' or 'rearward', got '" + std::string(x_word) + "'",
                     key + ".x");
  }
  if (y_word == "left") {
    frame.y = LateralAxis::kLeft;
  } else if (y_word == "right") {
    frame.y = LateralAxis::kRight;
  } else {
    throw InputError("frame.y must be 'left' or 'right', got '" + std::string(y_word) + "'",
                     key + ".y");
  }
  // forward × left = up; flipping exactly one of the two axes makes the frame left-handed.
  const bool right_handed =
      (frame.x == LongitudinalAxis::kForward) == (frame.y == LateralAxis::kLeft);
  if (!right_handed) {
    throw InputError("frame {x: " + std::string(x_word) + ", y: " + std::string(y_word) +
                         "} with z up is left-handed; use {x: forward, y: left} or "
                         "{x: rearward, y: right}",
                     key);
  }
  return frame;
}

}  // namespace suspopt
