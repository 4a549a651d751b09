// Checks shared by the validations of a mechanism and of an axle: each throws InputError at the
// file key `key`.
#pragma once

#include <string>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// "[x, y, z]" as a message shows a point.
std::string FormatPoint(const Vec3& v);

// Throws for a non-finite coordinate or one beyond limits::kMaxCoordinateMm; `what` names the
// point in the message.
void RequireFinite(const Vec3& v, const std::string& what, const std::string& key);

// Throws for a name that breaks the rules of core/common/names.h.
void RequirePartName(const std::string& name, const std::string& key);

}  // namespace suspopt
