#include "core/kinematics/link.h"

namespace suspopt {

std::string_view ToString(LinkType type) {
  switch (type) {
    case LinkType::kSS:
      return "SS";
    case LinkType::kRS:
      return "RS";
    case LinkType::kSR:
      return "SR";
    case LinkType::kRR:
      return "RR";
    case LinkType::kStrut:
      return "strut";
  }
  return "?";
}

std::optional<LinkType> ParseLinkType(std::string_view word) {
  if (word == "SS") return LinkType::kSS;
  if (word == "RS") return LinkType::kRS;
  if (word == "SR") return LinkType::kSR;
  if (word == "RR") return LinkType::kRR;
  if (word == "strut") return LinkType::kStrut;
  return std::nullopt;
}

int ChassisJointCount(LinkType type) {
  return (type == LinkType::kRS || type == LinkType::kRR) ? 2 : 1;
}

int CarrierPointCount(LinkType type) {
  return (type == LinkType::kSR || type == LinkType::kRR) ? 2 : 1;
}

}  // namespace suspopt
