// Link kinds: how a link between the chassis and the wheel carrier holds the carrier (paper,
// fig. 1). Each kind is one class, registered by its name beside the others: the mechanism file's
// `type`, the mechanism's constraint equations, what a point on the link moves with, the link's
// part in the steering axis and the joint fit of the synthesis (chosen by the kind's constraints)
// all come from it, so no code outside this file and link_kind.cc names a built-in kind
// (docs/library.md "Link kinds"). A program or a test may Add its own kind, with constraint kinds
// of its own (UserConstraintKind).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/position_constraint.h"

namespace suspopt {

// What a point given `on:` a link (a damper's or a rod's end) moves with.
enum class LinkBody {
  kRigid,        // the link is a body fixed by its joints: any point moves with it
  kSpinsOnAxis,  // a rod between two ball joints spins freely about its axis: only points on it
  kNone,         // no body of its own (a strut: its lower body is the carrier)
};

// The part a link plays in the steering axis (the kingpin).
enum class SteeringRole {
  kNone,
  kBallJoint,  // its carrier point is one of the axis' two ball joints (an RS wishbone)
  kTopMount,   // its chassis joint is the axis' upper point (a strut's); no rack may move it
};

// One kind of link. Immutable and thread-safe: mechanisms share their kinds.
class LinkKind {
 public:
  virtual ~LinkKind() = default;

  // The mechanism file's `type` ("SS", "RS", "SR", "RR", "strut"): a part name
  // (core/common/names.h).
  virtual std::string_view name() const = 0;
  // Chassis joints and carrier points a link of this kind has, each at least 1.
  virtual int chassis_joint_count() const = 0;
  virtual int carrier_point_count() const = 0;
  // The scalar position equations it adds, 1 to 5 (a carrier of one degree of freedom has 5).
  virtual int constraint_count() const = 0;
  // Appends its constraint_count() equations to `out`: each with its kind (unplaced: the
  // mechanism places it at design), `carrier_point` and `chassis_joint`. `joints` and `points`
  // hold the mechanism's indices of the link's chassis joints and carrier points, in file order.
  virtual void AppendConstraints(std::span<const int> joints, std::span<const int> points,
                                 std::vector<PositionConstraint>* out) const = 0;

  virtual LinkBody body() const { return LinkBody::kRigid; }
  virtual SteeringRole steering_role() const { return SteeringRole::kNone; }
};

// Thread-safe; kinds are added under a lock and never removed.
class LinkKindRegistry {
 public:
  // The built-in kinds: SS, RS, SR, RR (constant distances between S and R joint pairs) and strut
  // (a McPherson strut's top mount on an axis fixed in the carrier); a program may Add its own.
  static LinkKindRegistry& Global();

  // Throws std::invalid_argument for a null kind, a name that is not a part name or is registered,
  // or counts out of range (see LinkKind).
  void Add(std::shared_ptr<const LinkKind> kind);
  // The kind named `name`, or null.
  std::shared_ptr<const LinkKind> Find(std::string_view name) const;
  // "SS, RS, SR, RR or strut": for messages.
  std::string NameList() const;
  // "SS = 1, RS = 2, ...": each kind's constraint count, for messages.
  std::string ConstraintCounts() const;

 private:
  mutable std::mutex mutex_;
  std::deque<std::shared_ptr<const LinkKind>> kinds_;
};

}  // namespace suspopt
