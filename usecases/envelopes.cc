#include "usecases/envelopes.h"

#include <cstdio>

#include "core/common/input_limits.h"

namespace suspopt {

EnvelopedMechanism WithEnvelopes(const Mechanism& mechanism) {
  std::vector<std::string> defaulted;
  Mechanism enveloped =
      mechanism.WithDefaultEnvelopes(limits::kDefaultEnvelopeHalfWidthMm, &defaulted);
  return {.mechanism = std::move(enveloped), .defaulted = std::move(defaulted)};
}

std::string EnvelopedMechanism::source() const {
  char box[64];
  std::snprintf(box, sizeof box, "a box of ±%g mm around", limits::kDefaultEnvelopeHalfWidthMm);
  if (defaulted.empty()) return "the file's";
  if (defaulted.size() == mechanism.chassis_joints().size()) {
    return std::string(box) + " every joint (the default: the file gives none)";
  }
  std::string ids;
  for (const std::string& id : defaulted) ids += (ids.empty() ? "" : ", ") + id;
  return "the file's; " + std::string(box) + " " + ids + " (the default: the file gives none)";
}

}  // namespace suspopt
