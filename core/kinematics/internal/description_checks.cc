#include "core/kinematics/internal/description_checks.h"

#include <sstream>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"

namespace suspopt {

std::string FormatPoint(const Vec3& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

void RequireFinite(const Vec3& v, const std::string& what, const std::string& key) {
  if (!v.allFinite())
    throw InputError(what + " has a non-finite coordinate " + FormatPoint(v), key);
  if (v.cwiseAbs().maxCoeff() > limits::kMaxCoordinateMm) {
    std::ostringstream limit;
    limit << limits::kMaxCoordinateMm;
    throw InputError(what + " at " + FormatPoint(v) + " is beyond the plausible limit of ±" +
                         limit.str() + " mm per coordinate",
                     key);
  }
}

void RequirePartName(const std::string& name, const std::string& key) {
  if (const std::string problem = PartNameProblem(name); !problem.empty()) {
    throw InputError(problem, key);
  }
}

}  // namespace suspopt
