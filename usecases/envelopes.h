// The envelopes a whole-mechanism run keeps every chassis joint in (docs/optimisation.md
// "Envelopes"): the file's, else a box of limits::kDefaultEnvelopeHalfWidthMm around the joint.
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/mechanism.h"

namespace suspopt {

struct EnvelopedMechanism {
  Mechanism mechanism;                 // every joint with an envelope
  std::vector<std::string> defaulted;  // the joints ("link.joint") that took the default box
  // For tables and reports: "the file's", or which joints took the default box.
  std::string source() const;
};

EnvelopedMechanism WithEnvelopes(const Mechanism& mechanism);

}  // namespace suspopt
