#include "core/kinematics/link_kind.h"

#include <stdexcept>

#include "core/common/names.h"

namespace suspopt {
namespace {

// SS, RS, SR and RR: one constant distance per (chassis joint, carrier point) pair, an R side
// being a revolute joint materialised by two spherical joints (paper, fig. 1).
class DistanceLink : public LinkKind {
 public:
  int constraint_count() const override { return chassis_joint_count() * carrier_point_count(); }
  void AppendConstraints(std::span<const int> joints, std::span<const int> points,
                         std::vector<PositionConstraint>* out) const override {
    for (const int point : points) {
      for (const int joint : joints) {
        out->push_back(PositionConstraint{
            .kind = DistanceConstraint{}, .carrier_point = point, .chassis_joint = joint});
      }
    }
  }
};

// A rod between two ball joints (a toe link, a track rod, a pushrod-less five-link arm).
class SsLink final : public DistanceLink {
 public:
  std::string_view name() const override { return "SS"; }
  int chassis_joint_count() const override { return 1; }
  int carrier_point_count() const override { return 1; }
  LinkBody body() const override { return LinkBody::kSpinsOnAxis; }
};

// A wishbone: a revolute axis on the chassis, a ball joint on the carrier, which is then a ball
// joint of the steering axis.
class RsLink final : public DistanceLink {
 public:
  std::string_view name() const override { return "RS"; }
  int chassis_joint_count() const override { return 2; }
  int carrier_point_count() const override { return 1; }
  SteeringRole steering_role() const override { return SteeringRole::kBallJoint; }
};

// A ball joint on the chassis, a revolute axis on the carrier.
class SrLink final : public DistanceLink {
 public:
  std::string_view name() const override { return "SR"; }
  int chassis_joint_count() const override { return 1; }
  int carrier_point_count() const override { return 2; }
};

// A trailing or semi-trailing arm: revolute on both sides.
class RrLink final : public DistanceLink {
 public:
  std::string_view name() const override { return "RR"; }
  int chassis_joint_count() const override { return 2; }
  int carrier_point_count() const override { return 2; }
};

// A McPherson strut: its top mount (one chassis joint) on an axis fixed in the carrier through one
// carrier point, the axis' two normals two equations; the top mount is the steering axis' upper
// point.
class StrutLink final : public LinkKind {
 public:
  std::string_view name() const override { return "strut"; }
  int chassis_joint_count() const override { return 1; }
  int carrier_point_count() const override { return 1; }
  int constraint_count() const override { return 2; }
  void AppendConstraints(std::span<const int> joints, std::span<const int> points,
                         std::vector<PositionConstraint>* out) const override {
    for (const int normal : {0, 1}) {
      out->push_back(PositionConstraint{.kind = PointOnLineConstraint{.normal = normal},
                                        .carrier_point = points[0],
                                        .chassis_joint = joints[0]});
    }
  }
  LinkBody body() const override { return LinkBody::kNone; }
  SteeringRole steering_role() const override { return SteeringRole::kTopMount; }
};

}  // namespace

LinkKindRegistry& LinkKindRegistry::Global() {
  static LinkKindRegistry* const registry = [] {
    auto* r = new LinkKindRegistry;
    r->Add(std::make_shared<SsLink>());
    r->Add(std::make_shared<RsLink>());
    r->Add(std::make_shared<SrLink>());
    r->Add(std::make_shared<RrLink>());
    r->Add(std::make_shared<StrutLink>());
    return r;
  }();
  return *registry;
}

void LinkKindRegistry::Add(std::shared_ptr<const LinkKind> kind) {
  if (kind == nullptr) throw std::invalid_argument("LinkKindRegistry::Add: a null kind");
  const std::string name(kind->name());
  if (const std::string problem = PartNameProblem(name); !problem.empty()) {
    throw std::invalid_argument("LinkKindRegistry::Add: kind name: " + problem);
  }
  if (kind->chassis_joint_count() < 1 || kind->carrier_point_count() < 1 ||
      kind->constraint_count() < 1 || kind->constraint_count() > 5) {
    throw std::invalid_argument("LinkKindRegistry::Add: kind '" + name +
                                "' needs at least one chassis joint and carrier point and 1 to 5 "
                                "constraints");
  }
  std::lock_guard lock(mutex_);
  for (const auto& k : kinds_) {
    if (k->name() == name) {
      throw std::invalid_argument("LinkKindRegistry::Add: kind '" + name + "' is registered");
    }
  }
  kinds_.push_back(std::move(kind));
}

std::shared_ptr<const LinkKind> LinkKindRegistry::Find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& k : kinds_) {
    if (k->name() == name) return k;
  }
  return nullptr;
}

std::string LinkKindRegistry::NameList() const {
  std::lock_guard lock(mutex_);
  std::string list;
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (i > 0) list += i + 1 == kinds_.size() ? " or " : ", ";
    list += kinds_[i]->name();
  }
  return list;
}

std::string LinkKindRegistry::ConstraintCounts() const {
  std::lock_guard lock(mutex_);
  std::string list;
  for (const auto& k : kinds_) {
    if (!list.empty()) list += ", ";
    list += std::string(k->name()) + " = " + std::to_string(k->constraint_count());
  }
  return list;
}

}  // namespace suspopt
