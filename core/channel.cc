#include "core/channel.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace suspopt {
namespace {

double Value(double x) { return x; }
double Value(const Dual& x) { return x.value(); }

Vec3 ValuesOf(const Vec3Of<Dual>& v) { return {v.x().value(), v.y().value(), v.z().value()}; }

Vec3 Derivative(const Vec3Of<Dual>& v) {
  return {v.x().derivatives()(0), v.y().derivatives()(0), v.z().derivatives()(0)};
}

// The angular velocity ω of a rigid motion from two carrier vectors and their rates, ė_i = ω × e_i:
// the least-squares solution of Σ [e_i]×ᵀ[e_i]× ω = Σ e_i × ė_i, exact for a rigid motion and
// well posed while e1 and e2 are not parallel (they span the carrier triad).
Vec3 AngularVelocity(const Vec3Of<Dual>& g, const Vec3Of<Dual>& gs, const Vec3Of<Dual>& gd) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  for (const Vec3Of<Dual>* point : {&gd, &g}) {
    const Vec3 e = ValuesOf(*point) - ValuesOf(gs);
    const Vec3 rate = Derivative(*point) - Derivative(gs);
    normal += e.squaredNorm() * Eigen::Matrix3d::Identity() - e * e.transpose();
    rhs += e.cross(rate);
  }
  return normal.ldlt().solve(rhs);
}

template <typename T>
Vec3Of<T> FromTriad(const Vec3Of<T>& g, const Vec3Of<T>& gs, const Vec3Of<T>& gd,
                    const Vec3& triad) {
  const Vec3Of<T> e1 = gd - gs;
  const Vec3Of<T> e2 = g - gs;
  return gs + e1 * T(triad.x()) + e2 * T(triad.y()) + e1.cross(e2) * T(triad.z());
}

template <typename T>
WheelState<T> StateOf(const Mechanism& mechanism, const SteeringBallJoints& joints,
                      const Vec3Of<T>& g, const Vec3Of<T>& gs, const Vec3Of<T>& gd) {
  using std::atan2, std::sqrt;
  WheelState<T> w;
  const Vec3Of<T> axis = gd - gs;
  // atan(x/y) as atan2(s·x, s·y) with s the sign of y: the same angle, and Eigen's AutoDiff has
  // atan2 but no atan.
  const double s = Value(axis.y()) < 0.0 ? -1.0 : 1.0;
  w.delta = atan2(T(s * axis.x()), T(s * axis.y()));
  w.gamma = atan2(T(s * axis.z()), T(s * axis.y()));
  w.center = gs;
  const T length = sqrt(T(axis.squaredNorm()));
  const Vec3Of<T> a = axis * T(-mechanism.axis_orientation()) / length;  // unit, outboard
  w.spin_axis = a;
  const Vec3Of<T> up = FrameConvention::Up().cast<T>();
  const Vec3Of<T> down_in_plane = up - a.dot(up) * a;
  const T down_norm = sqrt(T(down_in_plane.squaredNorm()));
  w.contact = gs - down_in_plane * T(T(mechanism.wheel_radius()) / down_norm);
  const Vec3Of<T> o = mechanism.outboard().cast<T>();
  const Vec3Of<T> f = mechanism.frame().Forward().cast<T>();
  w.camber = atan2(T(-a.dot(up)), T(a.dot(o)));
  w.toe_in = atan2(T(a.dot(f)), T(a.dot(o)));
  w.lateral_contact = w.contact.dot(o);
  w.g = g;
  w.gd = gd;
  if constexpr (std::is_same_v<T, Dual>) {
    w.omega = AngularVelocity(g, gs, gd);
    w.center_velocity = Derivative(gs);
  }
  w.kingpin_lower = w.kingpin_upper = w.kingpin_direction = Vec3Of<T>::Zero();
  if (joints.found()) {
    w.kingpin_lower = FromTriad(g, gs, gd, mechanism.carrier_triad(joints.lower));
    w.kingpin_upper = FromTriad(g, gs, gd, mechanism.carrier_triad(joints.upper));
    const Vec3Of<T> d = w.kingpin_upper - w.kingpin_lower;
    w.kingpin_direction = d * T(T(1.0) / sqrt(T(d.squaredNorm())));
  }
  return w;
}

Vec3Of<Dual> Seeded(const Vec3& value, const Vec3& derivative) {
  Vec3Of<Dual> v;
  for (int k = 0; k < 3; ++k) {
    v(k) = Dual(value(k), Eigen::Matrix<double, 1, 1>(derivative(k)));
  }
  return v;
}

// Each channel is one template, instantiated for double (its value) and Dual (its rate).
template <typename T>
T ToeDeg(const ChannelContext&, const WheelState<T>& w) {
  return w.delta * kDegPerRad;
}
template <typename T>
T CamberDeg(const ChannelContext&, const WheelState<T>& w) {
  return w.gamma * kDegPerRad;
}
template <typename T>
T DToeDeg(const ChannelContext& c, const WheelState<T>& w) {
  return (w.delta - c.design.delta) * kDegPerRad;
}
template <typename T>
T DCamberDeg(const ChannelContext& c, const WheelState<T>& w) {
  return (w.gamma - c.design.gamma) * kDegPerRad;
}
template <typename T>
T TrackMm(const ChannelContext& c, const WheelState<T>& w) {
  return w.contact.y() - c.design.contact.y();
}
template <typename T>
T WheelbaseMm(const ChannelContext& c, const WheelState<T>& w) {
  return w.contact.x() - c.design.contact.x();
}
template <typename T>
T CenterXMm(const ChannelContext&, const WheelState<T>& w) {
  return w.center.x();
}
template <typename T>
T CenterYMm(const ChannelContext&, const WheelState<T>& w) {
  return w.center.y();
}
template <typename T>
T CenterZMm(const ChannelContext&, const WheelState<T>& w) {
  return w.center.z();
}
template <typename T>
T ContactXMm(const ChannelContext&, const WheelState<T>& w) {
  return w.contact.x();
}
template <typename T>
T ContactYMm(const ChannelContext&, const WheelState<T>& w) {
  return w.contact.y();
}
template <typename T>
T ContactZMm(const ChannelContext&, const WheelState<T>& w) {
  return w.contact.z();
}
template <typename T>
T ToeInDeg(const ChannelContext&, const WheelState<T>& w) {
  return w.toe_in * kDegPerRad;
}
template <typename T>
T CamberConvDeg(const ChannelContext&, const WheelState<T>& w) {
  return w.camber * kDegPerRad;
}
template <typename T>
T LateralContactMm(const ChannelContext&, const WheelState<T>& w) {
  return w.lateral_contact;
}

// The state at `pose`, and the state at `pose` seeded with the pose direction `direction`.
WheelState<double> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                           const CarrierPose& pose) {
  return StateOf<double>(mechanism, joints, pose.g, pose.gs, pose.gd);
}
WheelState<Dual> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                         const CarrierPose& pose, const CarrierPose& direction) {
  return StateOf<Dual>(mechanism, joints, Seeded(pose.g, direction.g),
                       Seeded(pose.gs, direction.gs), Seeded(pose.gd, direction.gd));
}

// Where the steering axis (through the lower ball joint along kingpin_direction) crosses the
// horizontal plane at height z.
template <typename T>
Vec3Of<T> SteeringAxisAt(const WheelState<T>& w, const T& z) {
  const Vec3Of<T>& s = w.kingpin_direction;
  return w.kingpin_lower + s * T((z - w.kingpin_lower.z()) / s.z());
}
// The wheel's heading: the horizontal direction in the wheel plane (⊥ the spin axis), pointing
// forward.
template <typename T>
Vec3Of<T> Heading(const ChannelContext& c, const WheelState<T>& w) {
  using std::sqrt;
  const Vec3Of<T> a = w.spin_axis.cross(FrameConvention::Up().cast<T>());
  const Vec3Of<T> f = c.mechanism.frame().Forward().cast<T>();
  const double sign = Value(T(a.dot(f))) < 0.0 ? -1.0 : 1.0;
  return a * T(T(sign) / sqrt(T(a.squaredNorm())));
}
template <typename T>
T CasterDeg(const ChannelContext& c, const WheelState<T>& w) {
  using std::atan2;
  const Vec3Of<T>& s = w.kingpin_direction;
  return atan2(T(-s.dot(c.mechanism.frame().Forward().cast<T>())), s.z()) * kDegPerRad;
}
template <typename T>
T KpiDeg(const ChannelContext& c, const WheelState<T>& w) {
  using std::atan2;
  const Vec3Of<T>& s = w.kingpin_direction;
  return atan2(T(-s.dot(c.mechanism.outboard().cast<T>())), s.z()) * kDegPerRad;
}
template <typename T>
T CasterOffsetMm(const ChannelContext& c, const WheelState<T>& w) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((p - w.contact).dot(c.mechanism.frame().Forward().cast<T>()));
}
template <typename T>
T ScrubRadiusMm(const ChannelContext& c, const WheelState<T>& w) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((w.contact - p).dot(c.mechanism.outboard().cast<T>()));
}
template <typename T>
T MechanicalTrailMm(const ChannelContext& c, const WheelState<T>& w) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((p - w.contact).dot(Heading(c, w)));
}
template <typename T>
T KingpinOffsetWcMm(const ChannelContext& c, const WheelState<T>& w) {
  const Vec3Of<T> q = SteeringAxisAt(w, w.center.z());
  return T((w.center - q).dot(c.mechanism.outboard().cast<T>()));
}
template <typename T>
T HubTrailMm(const ChannelContext& c, const WheelState<T>& w) {
  const Vec3Of<T> q = SteeringAxisAt(w, w.center.z());
  return T((q - w.center).dot(c.mechanism.frame().Forward().cast<T>()));
}

// Below this rotation rate (rad per mm of travel) the view's motion is a translation: the instant
// centre is at infinity, reported as +inf in both coordinates (never 0/0).
constexpr double kNoRotation = 1e-12;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

Vec3 FrontViewCentre(const WheelState<Dual>& w) {
  const Vec3 c = ValuesOf(w.center);
  const Vec3& v = w.center_velocity;
  if (!(std::abs(w.omega.x()) > kNoRotation)) return Vec3(c.x(), kInfinity, kInfinity);
  return c + Vec3(0.0, -v.z() / w.omega.x(), v.y() / w.omega.x());
}
// The side-view instant centre in the plane Y = Y_Gs: G_s + (v_z/ω_y, 0, −v_x/ω_y).
Vec3 SideViewCentre(const WheelState<Dual>& w) {
  const Vec3 c = ValuesOf(w.center);
  const Vec3& v = w.center_velocity;
  if (!(std::abs(w.omega.y()) > kNoRotation)) return Vec3(kInfinity, c.y(), kInfinity);
  return c + Vec3(v.z() / w.omega.y(), 0.0, -v.x() / w.omega.y());
}

Dual FvicY(const ChannelContext&, const WheelState<Dual>& w) {
  return Dual(FrontViewCentre(w).y());
}
Dual FvicZ(const ChannelContext&, const WheelState<Dual>& w) {
  return Dual(FrontViewCentre(w).z());
}
Dual SvicX(const ChannelContext&, const WheelState<Dual>& w) { return Dual(SideViewCentre(w).x()); }
Dual SvicZ(const ChannelContext&, const WheelState<Dual>& w) { return Dual(SideViewCentre(w).z()); }
// The kinematic roll centre of a symmetric axle: where the line from the contact point K through
// the front-view instant centre crosses the car's centre plane (Y = 0), as a height above the
// ground (the horizontal plane through K). That line is normal, in front view, to the velocity of
// the carrier point at K, so it is defined even when the instant centre is at infinity.
Dual RollCentreHeight(const ChannelContext&, const WheelState<Dual>& w) {
  const Vec3 k = ValuesOf(w.contact);
  const Vec3 v_k = w.center_velocity + w.omega.cross(k - ValuesOf(w.center));
  return Dual(k.y() * v_k.y() / v_k.z());
}

const Channel kChannels[] = {
    Channel{"toe_deg", "deg",
            "the paper's toe δ = atan((X_Gd − X_Gs)/(Y_Gd − Y_Gs)), in the file's frame",
            Channel::Kind::kValue, &ToeDeg<double>, &ToeDeg<Dual>},
    Channel{"camber_deg", "deg",
            "the paper's camber γ = atan((Z_Gd − Z_Gs)/(Y_Gd − Y_Gs)), in the file's frame",
            Channel::Kind::kValue, &CamberDeg<double>, &CamberDeg<Dual>},
    Channel{"d_toe_deg", "deg", "δ − δ at design (the paper's criterion)", Channel::Kind::kValue,
            &DToeDeg<double>, &DToeDeg<Dual>},
    Channel{"d_camber_deg", "deg", "γ − γ at design (the paper's criterion)", Channel::Kind::kValue,
            &DCamberDeg<double>, &DCamberDeg<Dual>},
    Channel{"dE_mm", "mm", "track variation Y_K − Y_K at design, K the contact point (the paper's)",
            Channel::Kind::kValue, &TrackMm<double>, &TrackMm<Dual>},
    Channel{"dL_mm", "mm", "wheelbase variation X_K − X_K at design (the paper's)",
            Channel::Kind::kValue, &WheelbaseMm<double>, &WheelbaseMm<Dual>},
    Channel{"wheel_center_x_mm", "mm", "X of the wheel centre G_s", Channel::Kind::kValue,
            &CenterXMm<double>, &CenterXMm<Dual>},
    Channel{"wheel_center_y_mm", "mm", "Y of the wheel centre G_s", Channel::Kind::kValue,
            &CenterYMm<double>, &CenterYMm<Dual>},
    Channel{"wheel_center_z_mm", "mm", "Z of the wheel centre G_s", Channel::Kind::kValue,
            &CenterZMm<double>, &CenterZMm<Dual>},
    Channel{"contact_x_mm", "mm", "X of K, the lowest point of the wheel circle",
            Channel::Kind::kValue, &ContactXMm<double>, &ContactXMm<Dual>},
    Channel{"contact_y_mm", "mm", "Y of the contact point K", Channel::Kind::kValue,
            &ContactYMm<double>, &ContactYMm<Dual>},
    Channel{"contact_z_mm", "mm", "Z of the contact point K", Channel::Kind::kValue,
            &ContactZMm<double>, &ContactZMm<Dual>},
    Channel{"toe_in_deg", "deg",
            "toe atan2(a·f, a·o) in top view, a the spin axis, o outboard, f forward; "
            "+ = toe-in",
            Channel::Kind::kValue, &ToeInDeg<double>, &ToeInDeg<Dual>},
    Channel{"camber_conv_deg", "deg",
            "camber atan2(−a·u, a·o) in front view, u up; + = top of the wheel leans "
            "outboard",
            Channel::Kind::kValue, &CamberConvDeg<double>, &CamberConvDeg<Dual>},
    Channel{"caster_deg", "deg",
            "caster: the steering axis s (through the outer ball joints, upward) in side view, "
            "atan2(−s·f, s·u); + = top of the axis leans rearward",
            Channel::Kind::kValue, &CasterDeg<double>, &CasterDeg<Dual>, true},
    Channel{"kpi_deg", "deg",
            "kingpin inclination: s in front view, atan2(−s·o, s·u); + = top of the axis leans "
            "inboard",
            Channel::Kind::kValue, &KpiDeg<double>, &KpiDeg<Dual>, true},
    Channel{"caster_offset_mm", "mm",
            "(P − K)·f, P where the steering axis meets the ground (the horizontal plane through "
            "K); + = P ahead of the contact point",
            Channel::Kind::kValue, &CasterOffsetMm<double>, &CasterOffsetMm<Dual>, true},
    Channel{"scrub_radius_mm", "mm",
            "kingpin offset at the ground (K − P)·o; + = the axis meets the ground inboard of K",
            Channel::Kind::kValue, &ScrubRadiusMm<double>, &ScrubRadiusMm<Dual>, true},
    Channel{"kingpin_offset_wc_mm", "mm",
            "(G_s − Q)·o, Q the steering axis at wheel-centre height; + = the axis passes inboard "
            "of the wheel centre",
            Channel::Kind::kValue, &KingpinOffsetWcMm<double>, &KingpinOffsetWcMm<Dual>, true},
    Channel{"mechanical_trail_mm", "mm",
            "(P − K)·h, h the wheel's forward heading (horizontal, in the wheel plane); + = P "
            "ahead of K along the wheel",
            Channel::Kind::kValue, &MechanicalTrailMm<double>, &MechanicalTrailMm<Dual>, true},
    Channel{"hub_trail_mm", "mm",
            "(Q − G_s)·f, the steering axis ahead of the wheel centre at its height; + = ahead",
            Channel::Kind::kValue, &HubTrailMm<double>, &HubTrailMm<Dual>, true},
    Channel{"roll_centre_height_mm", "mm",
            "height above the ground of the line from K through the front-view instant centre "
            "where it crosses the centre plane Y = 0 (symmetric axle); + = above the ground",
            Channel::Kind::kFirstOrder, nullptr, &RollCentreHeight},
    Channel{"fvic_y_mm", "mm",
            "Y of the front-view instant centre of the carrier (in the plane X = X_Gs); inf when "
            "the carrier does not rotate in front view (the centre is at infinity)",
            Channel::Kind::kFirstOrder, nullptr, &FvicY},
    Channel{"fvic_z_mm", "mm", "Z of the front-view instant centre", Channel::Kind::kFirstOrder,
            nullptr, &FvicZ},
    Channel{"svic_x_mm", "mm",
            "X of the side-view instant centre (in the plane Y = Y_Gs); inf when the carrier does "
            "not rotate in side view",
            Channel::Kind::kFirstOrder, nullptr, &SvicX},
    Channel{"svic_z_mm", "mm", "Z of the side-view instant centre", Channel::Kind::kFirstOrder,
            nullptr, &SvicZ},
    Channel{"camber_gain_deg_per_mm", "deg/mm",
            "d camber_conv_deg / d travel; + = camber grows (top leans out more) in bump",
            Channel::Kind::kRate, &CamberConvDeg<double>, &CamberConvDeg<Dual>},
    Channel{"bump_steer_deg_per_mm", "deg/mm",
            "d toe_in_deg / d travel; + = the wheel toes in as it rises", Channel::Kind::kRate,
            &ToeInDeg<double>, &ToeInDeg<Dual>},
    Channel{"track_rate_mm_per_mm", "mm/mm",
            "d (K·o) / d travel, the contact point's outboard motion per mm of bump; + = "
            "outboard",
            Channel::Kind::kRate, &LateralContactMm<double>, &LateralContactMm<Dual>},
};

}  // namespace

WheelState<double> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose) {
  return StateAt(mechanism, FindSteeringBallJoints(mechanism), pose);
}

WheelState<Dual> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose,
                                   const CarrierPose& velocity) {
  return StateAt(mechanism, FindSteeringBallJoints(mechanism), pose, velocity);
}

namespace {

WheelState<double> ValuesOf(const WheelState<Dual>& w) {
  WheelState<double> v;
  v.delta = w.delta.value();
  v.gamma = w.gamma.value();
  v.center = ValuesOf(w.center);
  v.contact = ValuesOf(w.contact);
  v.spin_axis = ValuesOf(w.spin_axis);
  v.camber = w.camber.value();
  v.toe_in = w.toe_in.value();
  v.lateral_contact = w.lateral_contact.value();
  v.kingpin_lower = ValuesOf(w.kingpin_lower);
  v.kingpin_upper = ValuesOf(w.kingpin_upper);
  v.kingpin_direction = ValuesOf(w.kingpin_direction);
  v.g = ValuesOf(w.g);
  v.gd = ValuesOf(w.gd);
  return v;
}

}  // namespace

std::span<const Channel> KinematicChannels() { return kChannels; }

SteeringBallJoints FindSteeringBallJoints(const Mechanism& mechanism) {
  int points[2];
  int count = 0;
  for (const Link& link : mechanism.links()) {
    if (link.type != LinkType::kRS) continue;
    if (count == 2) return {};
    points[count++] = mechanism.FindCarrierPoint(link.carrier[0]);
  }
  if (count != 2) return {};
  const auto height = [&](int p) {
    return mechanism.carrier_points()[static_cast<std::size_t>(p)].position.z();
  };
  if (height(points[0]) > height(points[1])) std::swap(points[0], points[1]);
  return {points[0], points[1]};
}

std::vector<Channel> ApplicableChannels(const Mechanism& mechanism) {
  const bool steering = FindSteeringBallJoints(mechanism).found();
  std::vector<Channel> channels;
  for (const Channel& c : kChannels) {
    if (!c.needs_steering_axis || steering) channels.push_back(c);
  }
  return channels;
}

const Channel* FindChannel(std::string_view name) {
  for (const Channel& c : kChannels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

namespace {

void RequireApplies(const Channel& channel, const SteeringBallJoints& joints) {
  if (channel.needs_steering_axis && !joints.found()) {
    throw std::logic_error(std::string(channel.name) +
                           " needs a steering axis through two outer ball joints (two RS arms)");
  }
}

}  // namespace

double DirectionalDerivative(const Mechanism& mechanism, const Channel& channel,
                             const CarrierPose& pose, const CarrierPose& direction) {
  if (channel.kind != Channel::Kind::kValue) {
    throw std::logic_error(std::string(channel.name) + " is not a value channel");
  }
  const SteeringBallJoints joints = FindSteeringBallJoints(mechanism);
  RequireApplies(channel, joints);
  const ChannelContext context{mechanism, StateAt(mechanism, joints, mechanism.design_pose())};
  return channel.dual(context, StateAt(mechanism, joints, pose, direction)).derivatives()(0);
}

const std::vector<double>& ChannelTable::column(std::string_view name) const {
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].name == name) return columns[c];
  }
  throw std::out_of_range("no channel '" + std::string(name) + "' in the table");
}

ChannelTable ComputeChannelTable(const Mechanism& mechanism, const SweepData& sweep,
                                 std::span<const Channel> channels) {
  // Found once: the per-position states below only read it.
  const SteeringBallJoints joints = FindSteeringBallJoints(mechanism);
  ChannelTable table;
  bool rates = false;
  for (const Channel& c : channels) {
    RequireApplies(c, joints);
    table.channels.push_back(c);
    rates = rates || c.kind != Channel::Kind::kValue;
  }
  if (rates && !sweep.with_velocities) {
    throw std::logic_error("rate and first-order channels need a sweep with velocities");
  }
  const ChannelContext context{mechanism,
                               StateAt(mechanism, joints, sweep.poses[sweep.grid.design_index])};
  const std::size_t n = sweep.solved_count();
  table.travel.reserve(n);
  table.columns.assign(channels.size(), std::vector<double>());
  for (auto& column : table.columns) column.reserve(n);
  for (std::size_t i = sweep.first_solved; i <= sweep.last_solved; ++i) {
    table.travel.push_back(sweep.grid.travel[i]);
    WheelState<Dual> moving;
    WheelState<double> state;
    if (rates) {
      // One evaluation for both: the values of the Dual state are the double state.
      moving = StateAt(mechanism, joints, sweep.poses[i], sweep.velocities[i]);
      state = ValuesOf(moving);
    } else {
      state = StateAt(mechanism, joints, sweep.poses[i]);
    }
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Channel& channel = channels[c];
      double value = 0.0;
      switch (channel.kind) {
        case Channel::Kind::kValue:
          value = channel.value(context, state);
          break;
        case Channel::Kind::kRate:
          value = channel.dual(context, moving).derivatives()(0);
          break;
        case Channel::Kind::kFirstOrder:
          value = channel.dual(context, moving).value();
          break;
      }
      table.columns[c].push_back(value);
    }
  }
  return table;
}

}  // namespace suspopt
