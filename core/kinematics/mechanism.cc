#include "core/kinematics/mechanism.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/kinematics/body_motion.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/internal/description_checks.h"
#include "core/kinematics/newton_sweep.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt {
namespace {

// The two chassis joints of an R pair (RS, RR) define its revolute axis.
void RequireRevoluteAxis(const Link& link) {
  if (link.chassis.size() == 2 &&
      (link.chassis[0].position - link.chassis[1].position).norm() < kCoincidentMm) {
    throw InputError("the two chassis joints of " + std::string(link.type()) + " link '" +
                         link.name + "' coincide at " + FormatPoint(link.chassis[0].position) +
                         ": they do not define a revolute axis",
                     "links." + link.name + ".chassis");
  }
}

// Every paper criterion has a scale coefficient in [0, 1]; every coefficient names a criterion.
void CheckScales(const SynthesisDescription& synthesis) {
  for (const Criterion& paper : PaperCriteria()) {
    if (!synthesis.Scale(paper.name)) {
      throw InputError("no scale coefficient for " + std::string(paper.name), "synthesis.scale");
    }
  }
  for (const auto& [criterion, q] : synthesis.scales) {
    if (FindCriterion(criterion) == nullptr) {
      throw InputError(
          "unknown criterion " + Quoted(criterion) + " (known: " + CriterionNameList() + ")",
          "synthesis.scale." + criterion);
    }
    if (!std::isfinite(q) || q < 0.0 || q > 1.0) {
      std::ostringstream value;
      value << q;
      throw InputError(std::string("scale coefficient ") + criterion + " = " + value.str() +
                           " is outside [0, 1]",
                       std::string("synthesis.scale.") + criterion);
    }
  }
}

// The box `half_width` around `center`; `key` the field it came from.
Box BoxAround(const Vec3& center, const Vec3& half_width, const std::string& key) {
  if (!half_width.allFinite() || (half_width.array() < 0.0).any() ||
      half_width.maxCoeff() > limits::kMaxHalfWidthMm) {
    throw InputError("envelope half_width must be finite, non-negative and at most 1e5 mm, got " +
                         FormatPoint(half_width),
                     key);
  }
  return Box{center - half_width, center + half_width};
}

// The envelope `envelope` of joint `id` at `position`: its half width around it or its box.
Box EnvelopeBox(const Vec3& position, const std::string& id, const EnvelopeDescription& envelope,
                const std::string& key) {
  if (envelope.half_width.has_value() == envelope.box.has_value()) {
    throw InputError("envelope of '" + id + "' needs either half_width or min and max", key);
  }
  if (envelope.half_width) return BoxAround(position, *envelope.half_width, key);
  const Box& box = *envelope.box;
  if (box.min.array().isNaN().any() || box.max.array().isNaN().any()) {
    throw InputError("envelope of '" + id + "' has a NaN bound", key);
  }
  RequireFinite(box.min, "envelope min of '" + id + "'", key);
  RequireFinite(box.max, "envelope max of '" + id + "'", key);
  if ((box.min.array() > box.max.array()).any()) {
    throw InputError("envelope of '" + id + "' has min " + FormatPoint(box.min) + " > max " +
                         FormatPoint(box.max),
                     key);
  }
  return box;
}

// A rocker's axis, arm and rod from its description (InputError when they are not finite or
// degenerate); `what` names it in messages, `key` its field.
RockerInfo RockerGeometry(const RockerDescription& rocker, const std::string& what,
                          const std::string& key) {
  RequireFinite(rocker.axis[0], what + " axis point", key + ".axis");
  RequireFinite(rocker.axis[1], what + " axis point", key + ".axis");
  RequireFinite(rocker.rod.point, what + " rod's lower end", key + ".rod.point");
  RequireFinite(rocker.rod.rocker_point, what + " rod's rocker end", key + ".rod.rocker_point");
  const Vec3 span = rocker.axis[1] - rocker.axis[0];
  if (span.norm() < kCoincidentMm) {
    throw InputError(what + " has coincident axis points: its axis is undefined", key + ".axis");
  }
  RockerInfo info;
  info.name = rocker.name;
  info.pivot = rocker.axis[0];
  info.axis = span.normalized();
  const Vec3 r = rocker.rod.rocker_point - info.pivot;
  info.centre = info.pivot + info.axis * info.axis.dot(r);
  info.arm = rocker.rod.rocker_point - info.centre;
  if (info.arm.norm() < kCoincidentMm) {
    throw InputError(what + " rod ends on the rocker's axis: it cannot turn the rocker",
                     key + ".rod.rocker_point");
  }
  info.arm_normal = info.axis.cross(info.arm);
  info.rod_length = (rocker.rod.rocker_point - rocker.rod.point).norm();
  if (info.rod_length < kCoincidentMm) {
    throw InputError(what + " rod has zero length", key + ".rod");
  }
  return info;
}

// The branch of the rocker's rod (±1) at design, where the rod must be more than 1 degree from a
// dead point.
double RockerBranch(const RockerInfo& info, const RockerDescription& rocker,
                    const std::string& what, const std::string& key) {
  // The angle at the circle's centre between the arm and the direction to the rod's lower end
  // (in the rocker's plane) is atan2(b, a); 0 or 180° is a dead point, where the branches meet.
  const Vec3 d = info.centre - rocker.rod.point;
  const double a = info.arm.dot(d);
  const double b = info.arm_normal.dot(d);
  const double transmission = std::atan2(b, a);
  if (std::abs(std::sin(transmission)) < std::sin(1.0 * kRadPerDeg)) {
    std::ostringstream angle;
    angle << transmission * kDegPerRad;
    throw InputError(what +
                         " rod is within 1 degree of a dead point at design (the rod in line "
                         "with the rocker's arm, seen along the axis: " +
                         angle.str() + " deg): the rocker's angle would not follow the travel",
                     key + ".rod");
  }
  return b > 0.0 ? -1.0 : 1.0;
}

// A rocker's torsion rate, when it has one, is in (0, kMaxTorsionRateNmPerDeg] N·m/deg.
void CheckTorsionRate(const RockerDescription& rocker, const std::string& what,
                      const std::string& key) {
  if (rocker.torsion_rate &&
      !(*rocker.torsion_rate > 0.0 && *rocker.torsion_rate <= limits::kMaxTorsionRateNmPerDeg)) {
    std::ostringstream text;
    text << what << " torsion rate " << *rocker.torsion_rate << " N·m/deg is outside (0, "
         << limits::kMaxTorsionRateNmPerDeg << "] N·m/deg";
    throw InputError(text.str(), key + ".torsion_rate");
  }
}

}  // namespace

Mechanism::Mechanism(MechanismDescription description) : description_(std::move(description)) {
  ValidateNames();
  ComputeWheelAxis();
  ComputeDesignPose();
  BuildConstraints();
  ResolveEnvelopes();
  ValidateTravel();
  ResolveSteering();
  ResolveRockers();
  ResolveDampers();
  ValidateVehicle();
}

int Mechanism::FindCarrierPoint(std::string_view name) const {
  for (std::size_t i = 0; i < description_.carrier.size(); ++i) {
    if (description_.carrier[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Mechanism::FindChassisJoint(std::string_view id) const {
  for (std::size_t i = 0; i < chassis_joints_.size(); ++i) {
    if (chassis_joints_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

void Mechanism::ValidateNames() {
  if (const std::string problem = MechanismNameProblem(description_.name); !problem.empty()) {
    throw InputError(problem, "name");
  }
  ValidateCarrierPoints();
  if (description_.links.empty()) throw InputError("the mechanism has no links", "links");
  // Every link adds at least one constraint: more than five cannot make mobility 1 (and would
  // make the checks below quadratic in the number of links).
  if (description_.links.size() > static_cast<std::size_t>(kConstraintCount)) {
    throw InputError("the mechanism has " + std::to_string(description_.links.size()) +
                         " links; a suspension with one degree of freedom has at most 5",
                     "links");
  }
  std::set<std::string> link_names;
  int constraint_total = 0;
  for (const Link& link : description_.links) {
    RequirePartName(link.name, "links");
    if (!link_names.insert(link.name).second) {
      throw InputError("link '" + link.name + "' is defined twice", "links." + link.name);
    }
    ValidateLink(link);
    constraint_total += link.kind->constraint_count();
  }
  if (constraint_total != kConstraintCount) {
    throw InputError("the links add up to " + std::to_string(constraint_total) +
                         " constraints; a suspension with one degree of freedom (the wheel "
                         "travel) needs exactly 5 (" +
                         LinkKindRegistry::Global().ConstraintCounts() + ")",
                     "links");
  }
  ResolveReferencePoint();
}

void Mechanism::ValidateCarrierPoints() const {
  std::set<std::string> seen;
  for (const CarrierPoint& point : description_.carrier) {
    const std::string key = "carrier." + point.name;
    RequirePartName(point.name, "carrier");
    if (!seen.insert(point.name).second) {
      throw InputError("carrier point '" + point.name + "' is defined twice", key);
    }
    RequireFinite(point.position, "carrier point '" + point.name + "'", key);
  }
}

void Mechanism::ValidateLink(const Link& link) const {
  const std::string key = "links." + link.name;
  if (link.kind == nullptr) {
    throw InputError("link '" + link.name + "' has no type (expected " +
                         LinkKindRegistry::Global().NameList() + ")",
                     key + ".type");
  }
  const std::string type(link.type());
  const auto count = [&](std::size_t needed, std::size_t found, const char* what) {
    if (found == needed) return;
    throw InputError("link '" + link.name + "' of type " + type + " needs " +
                         std::to_string(needed) + " " + what + (needed > 1 ? "s" : "") +
                         ", found " + std::to_string(found),
                     key + (std::string_view(what) == "chassis joint" ? ".chassis" : ".carrier"));
  };
  count(static_cast<std::size_t>(link.kind->chassis_joint_count()), link.chassis.size(),
        "chassis joint");
  count(static_cast<std::size_t>(link.kind->carrier_point_count()), link.carrier.size(),
        "carrier point");
  std::set<std::string> joint_names;
  for (const ChassisJoint& joint : link.chassis) {
    RequirePartName(joint.name, key + ".chassis");
    if (!joint_names.insert(joint.name).second) {
      throw InputError("link '" + link.name + "' has two chassis joints named '" + joint.name + "'",
                       key + ".chassis");
    }
    RequireFinite(joint.position, "chassis joint '" + link.name + "." + joint.name + "'",
                  key + ".chassis." + joint.name);
  }
  for (const std::string& point : link.carrier) {
    RequirePartName(point, key + ".carrier");
    if (FindCarrierPoint(point) < 0) {
      throw InputError("link '" + link.name + "' uses carrier point '" + point +
                           "', which is not in the carrier block",
                       key + ".carrier");
    }
  }
  RequireRevoluteAxis(link);
  if (link.carrier.size() == 2) {
    const auto at = [&](const std::string& name) {
      return description_.carrier[static_cast<std::size_t>(FindCarrierPoint(name))].position;
    };
    if ((at(link.carrier[0]) - at(link.carrier[1])).norm() < kCoincidentMm) {
      throw InputError("the two carrier points of " + type + " link '" + link.name +
                           "' coincide: they do not define a revolute axis",
                       key + ".carrier");
    }
  }
}

void Mechanism::ResolveReferencePoint() {
  if (description_.reference_point.empty()) {
    description_.reference_point = description_.links.front().carrier.front();
  }
  reference_point_ = FindCarrierPoint(description_.reference_point);
  if (reference_point_ < 0) {
    throw InputError(
        "reference_point '" + description_.reference_point + "' is not in the carrier block",
        "reference_point");
  }
}

void Mechanism::ComputeWheelAxis() {
  const WheelDescription& wheel = description_.wheel;
  RequireFinite(wheel.center, "wheel centre", "wheel.center");
  if (!std::isfinite(wheel.radius) || wheel.radius <= 0.0 ||
      wheel.radius > limits::kMaxWheelRadiusMm) {
    std::ostringstream limit;
    limit << limits::kMaxWheelRadiusMm;
    throw InputError("wheel radius must be a positive number of mm up to " + limit.str(),
                     "wheel.radius");
  }
  const FrameConvention& frame = description_.frame;
  const double lateral = wheel.center.dot(frame.Left());
  if (std::abs(lateral) < kCoincidentMm) {
    throw InputError("wheel centre lies on the car's centre plane (Y = 0): its side is undefined",
                     "wheel.center");
  }
  outboard_ = lateral > 0.0 ? frame.Left() : Vec3(-frame.Left());
  if (wheel.axis_point.has_value() == wheel.static_angles.has_value()) {
    throw InputError("give the spin axis by exactly one of wheel.axis_point and wheel.static",
                     "wheel");
  }
  Vec3 axis;
  if (wheel.axis_point) {
    RequireFinite(*wheel.axis_point, "wheel axis point", "wheel.axis_point");
    axis = *wheel.axis_point - wheel.center;
    if (axis.norm() < CarrierFrame::kMinSeparationMm) {
      throw InputError("wheel.axis_point coincides with wheel.center", "wheel.axis_point");
    }
  } else {
    const StaticWheelAngles& angles = *wheel.static_angles;
    if (!std::isfinite(angles.camber_deg) || !std::isfinite(angles.toe_deg) ||
        std::abs(angles.camber_deg) >= 45.0 || std::abs(angles.toe_deg) >= 45.0) {
      throw InputError("static camber and toe must be finite and within ±45°", "wheel.static");
    }
    // camber = atan2(−a·u, a·o), toe = atan2(a·f, a·o)  ⇒  a ∝ o + tan(toe) f − tan(camber) u.
    axis = outboard_ + std::tan(angles.toe_deg * kRadPerDeg) * frame.Forward() -
           std::tan(angles.camber_deg * kRadPerDeg) * FrameConvention::Up();
  }
  spin_axis_ = axis.normalized();
  if (spin_axis_.dot(outboard_) < 0.0) spin_axis_ = -spin_axis_;
  // The paper's angles (eq. 1) divide by the axis' lateral component.
  if (spin_axis_.dot(outboard_) < 0.5) {
    throw InputError("the spin axis is more than 60° away from the lateral direction", "wheel");
  }
}

void Mechanism::ComputeDesignPose() {
  const Vec3& gs = description_.wheel.center;
  const Vec3& m1 = description_.carrier[static_cast<std::size_t>(reference_point_)].position;
  // G_d: projection of M1 on the spin axis; G: projection of M1 on Zp, the axis through G_d normal
  // to the spin axis in the vertical plane that contains it.
  const Vec3 gd = gs + (m1 - gs).dot(spin_axis_) * spin_axis_;
  const Vec3 up = FrameConvention::Up();
  const Vec3 zp = (up - up.dot(spin_axis_) * spin_axis_).normalized();
  const Vec3 g = gd + (m1 - gd).dot(zp) * zp;
  design_pose_ = {g, gs, gd};
  try {
    const CarrierFrame frame(design_pose_);
    carrier_local_.clear();
    carrier_triad_.clear();
    for (const CarrierPoint& point : description_.carrier) {
      carrier_local_.push_back(frame.ToLocal(point.position));
      carrier_triad_.push_back(TriadCoordinates(design_pose_, point.position));
    }
  } catch (const InputError& error) {
    throw InputError(error.what(), "reference_point");
  }
  rigid_distances_ = DistancesOf(design_pose_);
  axis_orientation_ = (gs - gd).dot(spin_axis_) > 0.0 ? 1.0 : -1.0;
}

void Mechanism::BuildConstraints() {
  chassis_joints_.clear();
  std::vector<PositionConstraint> equations;
  for (std::size_t l = 0; l < description_.links.size(); ++l) {
    const Link& link = description_.links[l];
    std::vector<int> joints, points;
    for (std::size_t j = 0; j < link.chassis.size(); ++j) {
      joints.push_back(static_cast<int>(chassis_joints_.size()));
      chassis_joints_.push_back({link.JointId(j),
                                 static_cast<int>(l),
                                 static_cast<int>(j),
                                 link.chassis[j].position,
                                 {}});
    }
    for (const std::string& point : link.carrier) points.push_back(FindCarrierPoint(point));
    const std::size_t before = equations.size();
    link.kind->AppendConstraints(joints, points, &equations);
    // A kind of a program's own is checked as the library's are trusted: its count, its indices
    // among the link's own joints and points, its constraint kinds present.
    const std::string kind = "link kind '" + std::string(link.type()) + "' ";
    if (equations.size() - before != static_cast<std::size_t>(link.kind->constraint_count())) {
      throw std::logic_error(kind + "appended " + std::to_string(equations.size() - before) +
                             " constraints, not its " +
                             std::to_string(link.kind->constraint_count()));
    }
    for (std::size_t k = before; k < equations.size(); ++k) {
      const PositionConstraint& c = equations[k];
      if (std::find(joints.begin(), joints.end(), c.chassis_joint) == joints.end() ||
          std::find(points.begin(), points.end(), c.carrier_point) == points.end()) {
        throw std::logic_error(kind + "appended a constraint on a joint or point not its link's");
      }
      if (const auto* user = std::get_if<UserConstraint>(&c.kind); user && !user->kind) {
        throw std::logic_error(kind + "appended a UserConstraint without its kind");
      }
    }
  }
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    constraints_[k] = std::move(equations[k]);
    PlaceConstraint(constraints_[k]);
  }
}

void Mechanism::PlaceConstraint(PositionConstraint& c) const {
  const ChassisJointInfo& info = chassis_joints_[static_cast<std::size_t>(c.chassis_joint)];
  const CarrierPoint& point = description_.carrier[static_cast<std::size_t>(c.carrier_point)];
  c.chassis = info.position;
  c.triad = carrier_triad_[static_cast<std::size_t>(c.carrier_point)];
  const ConstraintPlacement at{.chassis = c.chassis,
                               .point = point.position,
                               .design_pose = design_pose_,
                               .link = description_.links[static_cast<std::size_t>(info.link)].name,
                               .joint = info.id,
                               .carrier_point = point.name};
  std::visit([&](auto& kind) { kind.Place(at); }, c.kind);
}

void Mechanism::SetChassisJoints(const std::vector<Vec3>& joints) {
  if (joints.size() != chassis_joints_.size()) {
    throw std::invalid_argument("SetChassisJoints: " + std::to_string(joints.size()) +
                                " joints for a mechanism of " +
                                std::to_string(chassis_joints_.size()));
  }
  // What a move changes, to restore when the moved design is not a mechanism.
  std::vector<Vec3> before;
  before.reserve(joints.size());
  for (const ChassisJointInfo& info : chassis_joints_) before.push_back(info.position);
  const auto constraints = constraints_;
  const auto place = [&](const std::vector<Vec3>& positions) {
    for (std::size_t j = 0; j < positions.size(); ++j) {
      ChassisJointInfo& info = chassis_joints_[j];
      info.position = positions[j];
      description_.links[static_cast<std::size_t>(info.link)]
          .chassis[static_cast<std::size_t>(info.joint)]
          .position = positions[j];
    }
  };
  place(joints);
  try {
    for (std::size_t j = 0; j < joints.size(); ++j) {
      // The message only where it is thrown: a move allocates nothing for its checks.
      if (joints[j].allFinite() && joints[j].cwiseAbs().maxCoeff() <= limits::kMaxCoordinateMm) {
        continue;
      }
      const Link& link = description_.links[static_cast<std::size_t>(chassis_joints_[j].link)];
      RequireFinite(joints[j], "chassis joint '" + chassis_joints_[j].id + "'",
                    "links." + link.name + ".chassis");
    }
    for (const Link& link : description_.links) RequireRevoluteAxis(link);
    for (PositionConstraint& c : constraints_) PlaceConstraint(c);
    // Points on links live in frames of their links' joints; the rockers' senses follow the
    // carrier's motion, which the joints make.
    if (!rockers_.empty() || !dampers_.empty()) {
      auto rockers = rockers_;
      auto dampers = dampers_;
      try {
        ResolveRockers();
        ResolveDampers();
      } catch (...) {
        rockers_ = std::move(rockers);
        dampers_ = std::move(dampers);
        throw;
      }
    }
  } catch (...) {
    place(before);
    constraints_ = constraints;
    throw;
  }
}

void Mechanism::ResolveEnvelopes() {
  if (!description_.synthesis) return;
  const SynthesisDescription& synthesis = *description_.synthesis;
  CheckScales(synthesis);
  if (synthesis.default_half_width) {
    for (ChassisJointInfo& joint : chassis_joints_) {
      joint.envelope =
          BoxAround(joint.position, *synthesis.default_half_width, "synthesis.envelope.default");
    }
  }
  std::set<int> given;
  for (const auto& [id, envelope] : synthesis.joint_envelopes) {
    const std::string key = "synthesis.envelope." + id;
    const int index = FindChassisJoint(id);
    if (index >= 0 && !given.insert(index).second) {
      throw InputError("two envelopes for '" + id + "'", key);
    }
    if (index < 0) {
      throw InputError(
          "envelope for " + Quoted(id) + ", which is not a chassis joint (expected link.joint)",
          key);
    }
    ChassisJointInfo& joint = chassis_joints_[static_cast<std::size_t>(index)];
    joint.envelope = EnvelopeBox(joint.position, id, envelope, key);
  }
  for (const ChassisJointInfo& joint : chassis_joints_) {
    const double violation = joint.envelope.Violation(joint.position);
    if (violation > Box::kTolerance) {
      std::ostringstream distance;
      distance << violation;
      throw InputError("the initial position " + FormatPoint(joint.position) + " of '" + joint.id +
                           "' lies " + distance.str() + " mm outside its envelope",
                       "synthesis.envelope." + joint.id);
    }
  }
}

Mechanism Mechanism::WithDefaultEnvelopes(double half_width,
                                          std::vector<std::string>* defaulted) const {
  Mechanism copy = *this;
  for (ChassisJointInfo& joint : copy.chassis_joints_) {
    if (joint.envelope.IsBounded()) continue;
    // An axis the file bounds keeps its bounds; the others get the default.
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(joint.envelope.min(k)))
        joint.envelope.min(k) = joint.position(k) - half_width;
      if (!std::isfinite(joint.envelope.max(k)))
        joint.envelope.max(k) = joint.position(k) + half_width;
    }
    if (defaulted != nullptr) defaulted->push_back(joint.id);
  }
  return copy;
}

MechanismDescription WithChassisJoints(const Mechanism& mechanism,
                                       const std::vector<Vec3>& joints) {
  MechanismDescription d = mechanism.description();
  const std::vector<ChassisJointInfo>& infos = mechanism.chassis_joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    d.links[static_cast<std::size_t>(infos[j].link)]
        .chassis[static_cast<std::size_t>(infos[j].joint)]
        .position = joints[j];
  }
  if (d.synthesis) {
    d.synthesis->default_half_width.reset();
    d.synthesis->joint_envelopes.clear();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Box& box = infos[j].envelope;
      if (box.IsBounded() && box.Violation(joints[j]) <= Box::kTolerance) {
        d.synthesis->joint_envelopes.emplace_back(infos[j].id, EnvelopeDescription{{}, box});
      }
    }
  }
  return d;
}

DriverValues Mechanism::RackAt(double rack_mm) const {
  DriverValues values(static_cast<int>(drivers_.size()));
  if (rack_driver_ >= 0) values.Set(rack_driver_, rack_mm);
  return values;
}

void Mechanism::ValidateTravel() const { TravelGrid::FromRange(description_.travel); }

void Mechanism::ResolveSteering() {
  if (!description_.steering) return;
  const SteeringDescription& steering = *description_.steering;
  const int joint = FindChassisJoint(steering.joint);
  if (joint < 0) {
    throw InputError("steering joint " + Quoted(steering.joint) +
                         " is not a chassis joint (expected link.joint)",
                     "steering.joint");
  }
  const ChassisJointInfo& info = chassis_joints_[static_cast<std::size_t>(joint)];
  if (description_.links[static_cast<std::size_t>(info.link)].kind->steering_role() ==
      SteeringRole::kTopMount) {
    throw InputError("steering joint '" + steering.joint +
                         "' is a strut's top mount: the rack moves a tie rod's inner joint",
                     "steering.joint");
  }
  if (!steering.direction.allFinite() || steering.direction.norm() < 1e-9) {
    throw InputError("steering direction " + FormatPoint(steering.direction) +
                         " has zero length (or is not finite): the rack needs a direction",
                     "steering.direction");
  }
  try {
    TravelGrid::FromRange(steering.travel);
  } catch (const InputError& e) {
    throw InputError(std::string("rack ") + e.what(), "steering.travel");
  }
  steering_ = SteeringRack{joint, steering.direction.normalized()};
  rack_driver_ = static_cast<int>(drivers_.size());
  drivers_.push_back(Driver{.kind = DriverKind::kRack,
                            .name = "rack",
                            .joints = {joint},
                            .direction = steering_->direction});
  for (PositionConstraint& c : constraints_) {
    if (c.chassis_joint == joint) {
      c.driver = rack_driver_;
      c.driver_direction = steering_->direction;
    }
  }
}

BodyPoint Mechanism::ResolveBodyPoint(const std::string& on, const Vec3& point,
                                      const std::string& what, const std::string& key,
                                      bool rockers) const {
  if (on == "carrier") {
    return BodyPoint{.body = Body::kCarrier, .coefficients = TriadCoordinates(design_pose_, point)};
  }
  if (rockers) {
    for (std::size_t r = 0; r < rockers_.size(); ++r) {
      if (rockers_[r].name == on) {
        return BodyPoint{
            .body = Body::kRocker, .index = static_cast<int>(r), .coefficients = point};
      }
    }
  }
  const auto link = std::find_if(description_.links.begin(), description_.links.end(),
                                 [&](const Link& l) { return l.name == on; });
  if (link == description_.links.end()) {
    throw InputError(what + " is on " + Quoted(on) + ", which is neither 'carrier' nor a link" +
                         (rockers ? " or a rocker" : ""),
                     key + ".on");
  }
  if (link->kind->body() == LinkBody::kNone) {
    throw InputError(what + " is on " + std::string(link->type()) + " link '" + link->name +
                         "', which has no body of its own: its lower body is the carrier (on: "
                         "carrier)",
                     key + ".on");
  }
  BodyPoint body{.body = Body::kLink, .index = static_cast<int>(link - description_.links.begin())};
  // The link's body: a chassis joint as origin, a carrier point and the second joint or point.
  const auto carrier_of = [&](const std::string& name) {
    return FramePoint{.on_carrier = true,
                      .value = carrier_triad_[static_cast<std::size_t>(FindCarrierPoint(name))]};
  };
  body.frame[0] = FramePoint{.value = link->chassis[0].position};
  body.frame[1] = carrier_of(link->carrier[0]);
  body.frame[2] = link->chassis.size() == 2   ? FramePoint{.value = link->chassis[1].position}
                  : link->carrier.size() == 2 ? carrier_of(link->carrier[1])
                                              : body.frame[0];
  const auto at_design = [&](const FramePoint& p) {
    return p.on_carrier ? PointFromTriad(design_pose_, p.value) : p.value;
  };
  const Vec3 o = at_design(body.frame[0]);
  const Vec3 e1 = at_design(body.frame[1]) - o;
  const Vec3 e2 = at_design(body.frame[2]) - o;
  if (link->kind->body() == LinkBody::kSpinsOnAxis) {
    // A ball-jointed rod spins freely about its axis: only a point on the axis moves with it.
    const double along = (point - o).dot(e1) / e1.squaredNorm();
    const double off = (point - o - along * e1).norm();
    if (off > 1e-6 * std::max(1.0, e1.norm())) {
      std::ostringstream distance;
      distance << off;
      throw InputError(what + " is " + distance.str() + " mm off the axis of " +
                           std::string(link->type()) + " link '" + link->name +
                           "', which spins freely about it: put the point on the axis",
                       key + ".point");
    }
    body.coefficients = Vec3(along, 0.0, 0.0);
  } else {
    Eigen::Matrix3d basis;
    basis << e1, e2, e1.cross(e2);
    body.coefficients = basis.partialPivLu().solve(point - o);
  }
  return body;
}

void Mechanism::ResolveRockers() {
  rockers_.clear();
  std::set<std::string> names;
  for (const RockerDescription& rocker : description_.rockers) {
    const std::string key = "rockers." + rocker.name;
    const std::string what = "rocker '" + rocker.name + "'";
    RequirePartName(rocker.name, "rockers");
    if (!names.insert(rocker.name).second) throw InputError(what + " is defined twice", key);
    if (rocker.name == "carrier" ||
        std::any_of(description_.links.begin(), description_.links.end(),
                    [&](const Link& l) { return l.name == rocker.name; })) {
      throw InputError(what + " has the name of " +
                           (rocker.name == "carrier" ? std::string("the carrier") : "a link") +
                           ": dampers name the body they are on",
                       key);
    }
    RockerInfo info = RockerGeometry(rocker, what, key);
    const auto later =
        std::find_if(description_.rockers.begin() + static_cast<long>(rockers_.size()) + 1,
                     description_.rockers.end(),
                     [&](const RockerDescription& r) { return r.name == rocker.rod.on; });
    if (later != description_.rockers.end()) {
      throw InputError(what + " rod is on rocker '" + later->name +
                           "', which is listed after it: list the rocker it hangs on first",
                       key + ".rod.on");
    }
    // A rod may end on a rocker listed before this one (an anti-roll bar's drop link on a
    // rocker): rockers_ holds just those, so a chain is solved in file order and cannot loop.
    info.rod_end = ResolveBodyPoint(rocker.rod.on, rocker.rod.point, what + " rod", key + ".rod",
                                    /*rockers=*/true);
    info.branch = RockerBranch(info, rocker, what, key);
    CheckTorsionRate(rocker, what, key);
    info.torsion_rate = rocker.torsion_rate;
    rockers_.push_back(info);
  }
  // The reported angle grows in bump: its sign at design from the exact pose velocity.
  if (rockers_.empty()) return;
  const CarrierPose& p = design_pose_;
  const CarrierPose v = PoseVelocity(*this, p);
  for (std::size_t r = 0; r < rockers_.size(); ++r) {
    const Dual angle = rockers_[r].Angle(BodyPointAt(*this, rockers_[r].rod_end, Seeded(p.g, v.g),
                                                     Seeded(p.gs, v.gs), Seeded(p.gd, v.gd)));
    rockers_[r].sense = DerivativeOf(angle) < 0.0 ? -1.0 : 1.0;
  }
}

void Mechanism::ResolveDampers() {
  dampers_.clear();
  std::set<std::string> names;
  for (const DamperDescription& damper : description_.dampers) {
    const std::string key = "dampers." + damper.name;
    RequirePartName(damper.name, "dampers");
    if (!names.insert(damper.name).second) {
      throw InputError("damper '" + damper.name + "' is defined twice", key);
    }
    if (std::any_of(rockers_.begin(), rockers_.end(),
                    [&](const RockerInfo& r) { return r.name == damper.name; })) {
      throw InputError("damper '" + damper.name +
                           "' has the name of a rocker: their columns (NAME_wheel_rate_n_per_mm) "
                           "would clash",
                       key);
    }
    RequireFinite(damper.chassis, "damper '" + damper.name + "' chassis point", key + ".chassis");
    RequireFinite(damper.point, "damper '" + damper.name + "' point", key + ".point");
    if ((damper.chassis - damper.point).norm() < kCoincidentMm) {
      throw InputError("damper '" + damper.name + "' has zero length", key);
    }
    if (damper.rate && !(*damper.rate > 0.0 && *damper.rate <= limits::kMaxSpringRateNPerMm)) {
      std::ostringstream text;
      text << "damper '" << damper.name << "' spring rate " << *damper.rate
           << " N/mm is outside (0, " << limits::kMaxSpringRateNPerMm << "] N/mm";
      throw InputError(text.str(), key + ".rate");
    }
    dampers_.push_back(DamperInfo{
        .name = damper.name,
        .chassis = damper.chassis,
        .end = ResolveBodyPoint(damper.on, damper.point, "damper '" + damper.name + "'", key,
                                /*rockers=*/true),
        .design_length = (damper.chassis - damper.point).norm(),
        .rate = damper.rate});
  }
}

void Mechanism::ValidateVehicle() const {
  if (!description_.vehicle) return;
  const VehicleDescription& v = *description_.vehicle;
  const auto positive = [](double value, const char* key, const char* what) {
    if (!std::isfinite(value) || value < limits::kMinVehicleDimensionMm ||
        value > limits::kMaxCoordinateMm) {
      std::ostringstream text;
      text << what << " " << value << " mm is outside the plausible range ["
           << limits::kMinVehicleDimensionMm << ", " << limits::kMaxCoordinateMm << "] mm";
      throw InputError(text.str(), key);
    }
  };
  positive(v.wheelbase, "vehicle.wheelbase", "wheelbase");
  positive(v.cg_height, "vehicle.cg_height", "centre-of-gravity height");
  if (v.track) positive(*v.track, "vehicle.track", "track");
  const auto fraction = [](double value, const char* key) {
    if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
      std::ostringstream text;
      text << "fraction " << value << " is outside [0, 1]";
      throw InputError(text.str(), key);
    }
  };
  fraction(v.brake_front_fraction, "vehicle.brake_front_fraction");
  fraction(v.drive_front_fraction, "vehicle.drive_front_fraction");
}

}  // namespace suspopt
