#include "usecases/mechanism_scene.h"

#include <stdexcept>

#include "core/kinematics/body_motion.h"
#include "core/kinematics/carrier_frame.h"

namespace suspopt {
namespace {

// Adds points and parts in the order the frames then fill them: `place` computes a point at a
// pose, once per position.
class SceneBuilder {
 public:
  using Place = std::function<Vec3(const CarrierPose&)>;

  int Fixed(std::string name, const Vec3& at) {
    scene_.points.push_back({.name = std::move(name), .fixed = true});
    places_.push_back([at](const CarrierPose&) { return at; });
    return static_cast<int>(places_.size()) - 1;
  }
  int Moving(std::string name, Place place) {
    scene_.points.push_back({.name = std::move(name), .fixed = false});
    places_.push_back(std::move(place));
    return static_cast<int>(places_.size()) - 1;
  }
  ScenePart& Part(ScenePartKind kind, std::string name) {
    scene_.parts.push_back(
        {.kind = kind, .name = std::move(name), .segments = {}, .triangles = {}});
    return scene_.parts.back();
  }
  MechanismScene& scene() { return scene_; }
  std::vector<Vec3> PlaceAll(const CarrierPose& pose) const {
    std::vector<Vec3> points;
    points.reserve(places_.size());
    for (const Place& place : places_) points.push_back(place(pose));
    return points;
  }

 private:
  MechanismScene scene_;
  std::vector<Place> places_;
};

}  // namespace

std::string_view ToString(ScenePartKind kind) {
  switch (kind) {
    case ScenePartKind::kLink:
      return "link";
    case ScenePartKind::kCarrier:
      return "carrier";
    case ScenePartKind::kRocker:
      return "rocker";
    case ScenePartKind::kRod:
      return "rod";
    case ScenePartKind::kDamper:
      return "damper";
  }
  return "link";
}

namespace {

// Links: each chassis joint to each carrier point, a wishbone's two arms filled between them.
void AddLinks(const Mechanism& mechanism, const std::vector<int>& joint_point,
              const std::vector<int>& carrier_point, SceneBuilder& b) {
  std::size_t first_joint = 0;
  for (const Link& link : mechanism.links()) {
    ScenePart& part = b.Part(ScenePartKind::kLink, link.name);
    std::vector<int> joints;
    for (std::size_t k = 0; k < link.chassis.size(); ++k) {
      joints.push_back(joint_point[first_joint + k]);
    }
    first_joint += link.chassis.size();
    for (const std::string& name : link.carrier) {
      const int p = carrier_point[static_cast<std::size_t>(mechanism.FindCarrierPoint(name))];
      for (const int j : joints) part.segments.emplace_back(j, p);
      if (joints.size() == 2) part.triangles.push_back({joints[0], joints[1], p});
    }
  }
}

// The carrier: the wheel centre to each carrier point, the fan between them filled.
void AddCarrier(int centre, const std::vector<int>& carrier_point, SceneBuilder& b) {
  ScenePart& carrier = b.Part(ScenePartKind::kCarrier, "carrier");
  for (const int p : carrier_point) carrier.segments.emplace_back(centre, p);
  for (std::size_t i = 0; i + 1 < carrier_point.size(); ++i) {
    carrier.triangles.push_back({centre, carrier_point[i], carrier_point[i + 1]});
  }
}

// Rocker r: the axis, the arm from the axis to the rod's end, the rod to its lower end.
// `mechanism` outlives the scene builder's places.
void AddRocker(const Mechanism& mechanism, std::size_t r, SceneBuilder& b) {
  const RockerInfo& info = mechanism.rockers()[r];
  const RockerDescription& rd = mechanism.description().rockers[r];
  const int a0 = b.Fixed(info.name + ".axis_1", rd.axis[0]);
  const int a1 = b.Fixed(info.name + ".axis_2", rd.axis[1]);
  const BodyPoint rod_end = info.rod_end;
  const auto lower = [&mechanism, rod_end](const CarrierPose& pose) {
    return BodyPointAt<double>(mechanism, rod_end, pose.g, pose.gs, pose.gd);
  };
  const Vec3 rocker_point = rd.rod.rocker_point;
  const int upper = b.Moving(info.name + ".rod_rocker_end",
                             [&mechanism, r, lower, rocker_point](const CarrierPose& pose) {
                               const RockerInfo& i = mechanism.rockers()[r];
                               return i.Turned(rocker_point, i.Angle<double>(lower(pose)));
                             });
  const int bottom = b.Moving(info.name + ".rod_lower_end", lower);
  const Vec3 foot = info.pivot + info.axis * info.axis.dot(rocker_point - info.pivot);
  const int hub = b.Fixed(info.name + ".arm_root", foot);
  ScenePart& rocker = b.Part(ScenePartKind::kRocker, info.name);
  rocker.segments = {{a0, a1}, {hub, upper}};
  rocker.triangles.push_back({a0, a1, upper});
  b.Part(ScenePartKind::kRod, info.name + " rod").segments = {{bottom, upper}};
}

void AddDampers(const Mechanism& mechanism, SceneBuilder& b) {
  for (const DamperInfo& damper : mechanism.dampers()) {
    const int top = b.Fixed(damper.name + ".chassis", damper.chassis);
    const BodyPoint end = damper.end;
    const int bottom = b.Moving(damper.name + ".end", [&mechanism, end](const CarrierPose& pose) {
      return BodyPointAt<double>(mechanism, end, pose.g, pose.gs, pose.gd);
    });
    b.Part(ScenePartKind::kDamper, damper.name).segments = {{top, bottom}};
  }
}

}  // namespace

MechanismScene SceneOf(const Mechanism& mechanism, const SweepData& sweep) {
  if (!sweep.design_solved) throw std::logic_error("SceneOf: the design position did not solve");
  SceneBuilder b;
  b.scene().wheel_radius = mechanism.wheel_radius();
  std::vector<int> joint_point;
  for (const ChassisJointInfo& j : mechanism.chassis_joints()) {
    joint_point.push_back(b.Fixed(j.id, j.position));
    if (j.envelope.IsBounded()) b.scene().envelopes.emplace_back(joint_point.back(), j.envelope);
  }
  std::vector<int> carrier_point;
  for (std::size_t i = 0; i < mechanism.carrier_points().size(); ++i) {
    const Vec3 triad = mechanism.carrier_triad(static_cast<int>(i));
    carrier_point.push_back(
        b.Moving("carrier." + mechanism.carrier_points()[i].name,
                 [triad](const CarrierPose& pose) { return PointFromTriad(pose, triad); }));
  }
  const int centre = b.Moving("wheel.centre", [](const CarrierPose& pose) { return pose.gs; });
  AddLinks(mechanism, joint_point, carrier_point, b);
  AddCarrier(centre, carrier_point, b);
  for (std::size_t r = 0; r < mechanism.rockers().size(); ++r) AddRocker(mechanism, r, b);
  AddDampers(mechanism, b);

  const Vec3 outboard_triad =
      TriadCoordinates(mechanism.design_pose(), mechanism.design_pose().gs + mechanism.outboard());
  MechanismScene& scene = b.scene();
  for (std::size_t i = sweep.first_solved; i <= sweep.last_solved; ++i) {
    const CarrierPose& pose = sweep.poses[i];
    scene.travel.push_back(sweep.TravelAt(i));
    scene.frames.push_back(b.PlaceAll(pose));
    scene.wheel.push_back(
        {.centre = pose.gs, .axis = (PointFromTriad(pose, outboard_triad) - pose.gs).normalized()});
  }
  return std::move(scene);
}

}  // namespace suspopt
