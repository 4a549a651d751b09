#include "core/kinematics/channel.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/common/names.h"
#include "core/kinematics/body_motion.h"
#include "core/kinematics/internal/wheel_state_eval.h"

namespace suspopt {
namespace {

// Each channel is one template, instantiated for double (its value) and Dual (its rate).
// The conventional quantities (docs/conventions.md), the same for a left and a right wheel and
// in either frame: toe (+ = toe-in), camber (+ = top of the wheel outboard), and the contact
// point's motion outboard and forward.
template <typename T>
T ToeDeg(const ChannelContext&, const WheelState<T>& w, int) {
  return w.toe_in * kDegPerRad;
}
template <typename T>
T CamberDeg(const ChannelContext&, const WheelState<T>& w, int) {
  return w.camber * kDegPerRad;
}
template <typename T>
T DToeDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  return (w.toe_in - c.design.toe_in) * kDegPerRad;
}
template <typename T>
T DCamberDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  return (w.camber - c.design.camber) * kDegPerRad;
}
template <typename T>
T DTrackMm(const ChannelContext& c, const WheelState<T>& w, int) {
  return w.lateral_contact - c.design.lateral_contact;
}
template <typename T>
T DWheelbaseMm(const ChannelContext& c, const WheelState<T>& w, int) {
  return (w.contact - c.design.contact.cast<T>()).dot(c.mechanism.frame().Forward().cast<T>());
}
// The paper's own (eq. 1-3), in the file's frame: their signs depend on the frame and the side.
template <typename T>
T PaperDeltaDeg(const ChannelContext&, const WheelState<T>& w, int) {
  return w.delta * kDegPerRad;
}
template <typename T>
T PaperGammaDeg(const ChannelContext&, const WheelState<T>& w, int) {
  return w.gamma * kDegPerRad;
}
template <typename T>
T PaperDDeltaDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  return (w.delta - c.design.delta) * kDegPerRad;
}
template <typename T>
T PaperDGammaDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  return (w.gamma - c.design.gamma) * kDegPerRad;
}
template <typename T>
T PaperDEMm(const ChannelContext& c, const WheelState<T>& w, int) {
  return w.contact.y() - c.design.contact.y();
}
template <typename T>
T PaperDLMm(const ChannelContext& c, const WheelState<T>& w, int) {
  return w.contact.x() - c.design.contact.x();
}
template <typename T>
T CenterXMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.center.x();
}
template <typename T>
T CenterYMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.center.y();
}
template <typename T>
T CenterZMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.center.z();
}
template <typename T>
T ContactXMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.contact.x();
}
template <typename T>
T ContactYMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.contact.y();
}
template <typename T>
T ContactZMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.contact.z();
}
template <typename T>
T LateralContactMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.lateral_contact;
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
T CasterDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  using std::atan2;
  const Vec3Of<T>& s = w.kingpin_direction;
  return atan2(T(-s.dot(c.mechanism.frame().Forward().cast<T>())), s.z()) * kDegPerRad;
}
template <typename T>
T KpiDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  using std::atan2;
  const Vec3Of<T>& s = w.kingpin_direction;
  return atan2(T(-s.dot(c.mechanism.outboard().cast<T>())), s.z()) * kDegPerRad;
}
template <typename T>
T CasterOffsetMm(const ChannelContext& c, const WheelState<T>& w, int) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((p - w.contact).dot(c.mechanism.frame().Forward().cast<T>()));
}
template <typename T>
T ScrubRadiusMm(const ChannelContext& c, const WheelState<T>& w, int) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((w.contact - p).dot(c.mechanism.outboard().cast<T>()));
}
template <typename T>
T MechanicalTrailMm(const ChannelContext& c, const WheelState<T>& w, int) {
  const Vec3Of<T> p = SteeringAxisAt(w, w.contact.z());
  return T((p - w.contact).dot(Heading(c, w)));
}
// In the chassis' side view (its forward and up axes) the steering axis s meets the ground at P;
// the contact point's perpendicular distance from that line is the caster offset times cos(caster).
template <typename T>
T NormalTrailMm(const ChannelContext& c, const WheelState<T>& w, int) {
  using std::sqrt;
  const Vec3Of<T>& s = w.kingpin_direction;
  const T forward = s.dot(c.mechanism.frame().Forward().cast<T>());
  return CasterOffsetMm(c, w, -1) * s.z() / sqrt(T(forward * forward + s.z() * s.z()));
}
template <typename T>
T KingpinOffsetWcMm(const ChannelContext& c, const WheelState<T>& w, int) {
  const Vec3Of<T> q = SteeringAxisAt(w, w.center.z());
  return T((w.center - q).dot(c.mechanism.outboard().cast<T>()));
}
template <typename T>
T HubTrailMm(const ChannelContext& c, const WheelState<T>& w, int) {
  const Vec3Of<T> q = SteeringAxisAt(w, w.center.z());
  return T((q - w.center).dot(c.mechanism.frame().Forward().cast<T>()));
}

// The instant centre of a view whose motion is a translation is at infinity, reported as +inf in
// both coordinates (never 0/0).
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

Dual FvicY(const ChannelContext&, const WheelState<Dual>& w, int) {
  return Dual(FrontViewCentre(w).y());
}
Dual FvicZ(const ChannelContext&, const WheelState<Dual>& w, int) {
  return Dual(FrontViewCentre(w).z());
}
Dual SvicX(const ChannelContext&, const WheelState<Dual>& w, int) {
  return Dual(SideViewCentre(w).x());
}
Dual SvicZ(const ChannelContext&, const WheelState<Dual>& w, int) {
  return Dual(SideViewCentre(w).z());
}
// The kinematic roll centre of a symmetric axle: where the line from the contact point K through
// the front-view instant centre crosses the car's centre plane (Y = 0), as a height above the
// ground (the horizontal plane through K). That line is normal, in front view, to the velocity of
// the carrier point at K, so it is defined even when the instant centre is at infinity.
Dual RollCentreHeight(const ChannelContext&, const WheelState<Dual>& w, int) {
  const Vec3 k = ValuesOf(w.contact);
  const Vec3 v_k = w.center_velocity + w.omega.cross(k - ValuesOf(w.center));
  return Dual(k.y() * v_k.y() / v_k.z());
}
// Its derivative along the travel, h = K_y v_y / v_z with v the velocity of the carrier point at
// K: dK is the contact point's own motion; dv = a_c + α × (K − G_s) + ω × (dK − v_c).
Dual RollCentreMigration(const ChannelContext&, const WheelState<Dual>& w, int) {
  const Vec3 c = ValuesOf(w.center);
  const Vec3 k = ValuesOf(w.contact);
  const Vec3 dk = Derivative(w.contact);
  const Vec3 v = w.center_velocity + w.omega.cross(k - c);
  const Vec3 dv =
      w.center_acceleration + w.alpha.cross(k - c) + w.omega.cross(dk - w.center_velocity);
  return Dual(dk.y() * v.y() / v.z() + k.y() * (dv.y() * v.z() - v.y() * dv.z()) / (v.z() * v.z()));
}

// Anti-geometry (after Milliken, Race Car Vehicle Dynamics, ch. 17): the force of a wheel acts on
// the carrier at P — the contact point with outboard brakes, the wheel centre for a drive torque
// reacted by the chassis (half shafts) — and the side-view line from P to the instant centre is
// normal to P's path, so tan θ = −(v_P · s)/(v_P · u), s the horizontal direction towards the
// car's middle (rearward at the front axle, forward at the rear) and u up; θ > 0 when the
// instant centre lies above the ground on the car's side. The percentage is 100 tan θ L/h times
// the axle's share of the force; defined also when the instant centre is at infinity.
double TanTheta(const ChannelContext& c, const Vec3& velocity) {
  const VehicleDescription& vehicle = *c.mechanism.vehicle();
  const Vec3 forward = c.mechanism.frame().Forward();
  const Vec3 s = vehicle.axle == Axle::kFront ? Vec3(-forward) : forward;
  return -velocity.dot(s) / velocity.dot(FrameConvention::Up());
}
Vec3 ContactPointVelocity(const WheelState<Dual>& w) {
  return w.center_velocity + w.omega.cross(ValuesOf(w.contact) - ValuesOf(w.center));
}
double AntiPercent(const ChannelContext& c, double tan_theta, double share) {
  const VehicleDescription& vehicle = *c.mechanism.vehicle();
  return 100.0 * tan_theta * vehicle.wheelbase / vehicle.cg_height * share;
}
Dual AntiDive(const ChannelContext& c, const WheelState<Dual>& w, int) {
  const VehicleDescription& vehicle = *c.mechanism.vehicle();
  return Dual(AntiPercent(c, TanTheta(c, ContactPointVelocity(w)), vehicle.brake_front_fraction));
}
Dual AntiSquat(const ChannelContext& c, const WheelState<Dual>& w, int) {
  const VehicleDescription& vehicle = *c.mechanism.vehicle();
  return Dual(AntiPercent(c, TanTheta(c, w.center_velocity), 1.0 - vehicle.drive_front_fraction));
}
Dual AntiLift(const ChannelContext& c, const WheelState<Dual>& w, int) {
  const VehicleDescription& vehicle = *c.mechanism.vehicle();
  if (vehicle.axle == Axle::kFront) {
    return Dual(AntiPercent(c, TanTheta(c, w.center_velocity), vehicle.drive_front_fraction));
  }
  return Dual(
      AntiPercent(c, TanTheta(c, ContactPointVelocity(w)), 1.0 - vehicle.brake_front_fraction));
}

// The road-wheel steer angle: the heading's rotation about the vertical from design, + = the wheel
// turns to the left (ISO 8855, counter-clockwise seen from above). Toe-in turns a left wheel to
// the right, so steer = −(toe_in − toe_in at design) on the left and + on the right.
template <typename T>
T SteerDeg(const ChannelContext& c, const WheelState<T>& w, int) {
  const double left = c.mechanism.outboard().dot(c.mechanism.frame().Left()) > 0.0 ? 1.0 : -1.0;
  return (w.toe_in - c.design.toe_in) * T(-left * kDegPerRad);
}

template <typename T>
T DamperLengthMm(const ChannelContext& c, const WheelState<T>& w, int damper) {
  using std::sqrt;
  const DamperInfo& d = c.mechanism.dampers()[static_cast<std::size_t>(damper)];
  const Vec3Of<T> v = d.chassis.cast<T>() - BodyPointAt(c.mechanism, d.end, w.g, w.center, w.gd);
  return sqrt(T(v.squaredNorm()));
}
// The spring's rate at the wheel, k · (dL/dz)², from the length's exact rate along the travel.
Dual WheelRate(const ChannelContext& c, const WheelState<Dual>& w, int damper) {
  const double ratio = DerivativeOf(DamperLengthMm(c, w, damper));
  return Dual(*c.mechanism.dampers()[static_cast<std::size_t>(damper)].rate * ratio * ratio);
}
// A torsion bar's rate at the wheel, k_θ · (dθ/dz)², k_θ in N·mm/rad.
Dual TorsionWheelRate(const ChannelContext& c, const WheelState<Dual>& w, int rocker) {
  const double rate = DerivativeOf(RockerAngleAt(c.mechanism, rocker, w.g, w.center, w.gd));
  const double n_mm_per_rad =
      *c.mechanism.rockers()[static_cast<std::size_t>(rocker)].torsion_rate * 1e3 * kDegPerRad;
  return Dual(n_mm_per_rad * rate * rate);
}
template <typename T>
T RockerAngleDeg(const ChannelContext& c, const WheelState<T>& w, int rocker) {
  return RockerAngleAt(c.mechanism, rocker, w.g, w.center, w.gd) * T(kDegPerRad);
}

const Channel kChannels[] = {
    Channel{"toe_deg", "deg",
            "toe atan2(a·f, a·o) in top view, a the spin axis, o outboard, f forward; + = toe-in",
            Channel::Kind::kValue, &ToeDeg<double>, &ToeDeg<Dual>},
    Channel{"camber_deg", "deg",
            "camber atan2(−a·u, a·o) in front view, u up; + = top of the wheel leans outboard "
            "(negative camber: top inboard)",
            Channel::Kind::kValue, &CamberDeg<double>, &CamberDeg<Dual>},
    Channel{"d_toe_deg", "deg", "toe − toe at design; + = more toe-in", Channel::Kind::kValue,
            &DToeDeg<double>, &DToeDeg<Dual>},
    Channel{"d_camber_deg", "deg",
            "camber − camber at design; + = the top of the wheel leans further outboard",
            Channel::Kind::kValue, &DCamberDeg<double>, &DCamberDeg<Dual>},
    Channel{"d_track_mm", "mm",
            "(K − K at design)·o, K the contact point; + = outboard (the half track grows)",
            Channel::Kind::kValue, &DTrackMm<double>, &DTrackMm<Dual>},
    Channel{"d_wheelbase_mm", "mm", "(K − K at design)·f; + = the contact point moves forward",
            Channel::Kind::kValue, &DWheelbaseMm<double>, &DWheelbaseMm<Dual>},
    Channel{"wheel_center_x_mm", "mm", "X of the wheel centre G_s in the file's frame",
            Channel::Kind::kValue, &CenterXMm<double>, &CenterXMm<Dual>},
    Channel{"wheel_center_y_mm", "mm", "Y of the wheel centre G_s in the file's frame",
            Channel::Kind::kValue, &CenterYMm<double>, &CenterYMm<Dual>},
    Channel{"wheel_center_z_mm", "mm", "Z of the wheel centre G_s", Channel::Kind::kValue,
            &CenterZMm<double>, &CenterZMm<Dual>},
    Channel{"contact_x_mm", "mm",
            "X of K, the lowest point of the wheel circle, in the file's frame",
            Channel::Kind::kValue, &ContactXMm<double>, &ContactXMm<Dual>},
    Channel{"contact_y_mm", "mm", "Y of the contact point K in the file's frame",
            Channel::Kind::kValue, &ContactYMm<double>, &ContactYMm<Dual>},
    Channel{"contact_z_mm", "mm", "Z of the contact point K", Channel::Kind::kValue,
            &ContactZMm<double>, &ContactZMm<Dual>},
    Channel{"paper_delta_deg", "deg",
            "the paper's toe δ = atan((X_Gd − X_Gs)/(Y_Gd − Y_Gs)), in the file's frame (its sign "
            "depends on the frame and the side)",
            Channel::Kind::kValue, &PaperDeltaDeg<double>, &PaperDeltaDeg<Dual>},
    Channel{"paper_gamma_deg", "deg",
            "the paper's camber γ = atan((Z_Gd − Z_Gs)/(Y_Gd − Y_Gs)), in the file's frame",
            Channel::Kind::kValue, &PaperGammaDeg<double>, &PaperGammaDeg<Dual>},
    Channel{"paper_d_delta_deg", "deg", "δ − δ at design (the paper's toe criterion)",
            Channel::Kind::kValue, &PaperDDeltaDeg<double>, &PaperDDeltaDeg<Dual>},
    Channel{"paper_d_gamma_deg", "deg", "γ − γ at design (the paper's camber criterion)",
            Channel::Kind::kValue, &PaperDGammaDeg<double>, &PaperDGammaDeg<Dual>},
    Channel{"paper_dE_mm", "mm", "the paper's track variation Y_K − Y_K at design",
            Channel::Kind::kValue, &PaperDEMm<double>, &PaperDEMm<Dual>},
    Channel{"paper_dL_mm", "mm", "the paper's wheelbase variation X_K − X_K at design",
            Channel::Kind::kValue, &PaperDLMm<double>, &PaperDLMm<Dual>},
    Channel{"caster_deg", "deg",
            "caster: the steering axis s (through the outer ball joints, upward) in side view, "
            "atan2(−s·f, s·u); + = top of the axis leans rearward",
            Channel::Kind::kValue, &CasterDeg<double>, &CasterDeg<Dual>, Channel::kSteeringAxis},
    Channel{"kpi_deg", "deg",
            "kingpin inclination: s in front view, atan2(−s·o, s·u); + = top of the axis leans "
            "inboard",
            Channel::Kind::kValue, &KpiDeg<double>, &KpiDeg<Dual>, Channel::kSteeringAxis},
    Channel{"caster_offset_mm", "mm",
            "(P − K)·f, P where the steering axis meets the ground (the horizontal plane through "
            "K); + = P ahead of the contact point",
            Channel::Kind::kValue, &CasterOffsetMm<double>, &CasterOffsetMm<Dual>,
            Channel::kSteeringAxis},
    Channel{"scrub_radius_mm", "mm",
            "kingpin offset at the ground (K − P)·o; + = the axis meets the ground inboard of K",
            Channel::Kind::kValue, &ScrubRadiusMm<double>, &ScrubRadiusMm<Dual>,
            Channel::kSteeringAxis},
    Channel{"kingpin_offset_wc_mm", "mm",
            "(G_s − Q)·o, Q the steering axis at wheel-centre height; + = the axis passes inboard "
            "of the wheel centre",
            Channel::Kind::kValue, &KingpinOffsetWcMm<double>, &KingpinOffsetWcMm<Dual>,
            Channel::kSteeringAxis},
    Channel{"mechanical_trail_mm", "mm",
            "(P − K)·h, h the wheel's forward heading (horizontal, in the wheel plane); + = P "
            "ahead of K along the wheel",
            Channel::Kind::kValue, &MechanicalTrailMm<double>, &MechanicalTrailMm<Dual>,
            Channel::kSteeringAxis},
    Channel{"normal_trail_mm", "mm",
            "the contact point's perpendicular distance from the steering axis in side view (the "
            "chassis' forward-up plane), caster_offset_mm · cos(caster); + = the axis meets the "
            "ground ahead of K (Lotus's 'mechanical trail')",
            Channel::Kind::kValue, &NormalTrailMm<double>, &NormalTrailMm<Dual>,
            Channel::kSteeringAxis},
    Channel{"hub_trail_mm", "mm",
            "(Q − G_s)·f, the steering axis ahead of the wheel centre at its height; + = ahead",
            Channel::Kind::kValue, &HubTrailMm<double>, &HubTrailMm<Dual>, Channel::kSteeringAxis},
    Channel{"steer_deg", "deg",
            "road-wheel steer angle: the heading's rotation about the vertical from design; + = "
            "the wheel turns left (counter-clockwise seen from above)",
            Channel::Kind::kValue, &SteerDeg<double>, &SteerDeg<Dual>, Channel::kRack},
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
    Channel{"rc_migration_mm_per_mm", "mm/mm",
            "d roll_centre_height_mm / d travel, exact (from the pose's second derivative); + = "
            "the roll centre rises as the wheel rises",
            Channel::Kind::kFirstOrder, nullptr, &RollCentreMigration},
    Channel{"anti_dive_pct", "%",
            "front axle, braking (outboard brakes): 100 tan θ L/h · brake_front_fraction, θ the "
            "side-view angle of the contact point's force line; + = the front resists dive",
            Channel::Kind::kFirstOrder, nullptr, &AntiDive, Channel::kFrontAxle},
    Channel{"anti_squat_pct", "%",
            "rear axle, driving (drive torque reacted by the chassis): 100 tan θ L/h · (1 − "
            "drive_front_fraction), θ from the wheel centre's path; + = the rear resists squat",
            Channel::Kind::kFirstOrder, nullptr, &AntiSquat, Channel::kRearAxle},
    Channel{"anti_lift_pct", "%",
            "front axle driving (from the wheel centre's path, drive_front_fraction) or rear axle "
            "braking (from the contact point's, 1 − brake_front_fraction); + = resists lift",
            Channel::Kind::kFirstOrder, nullptr, &AntiLift, Channel::kVehicle},
    Channel{"camber_gain_deg_per_mm", "deg/mm",
            "d camber_deg / d travel; + = camber grows (top leans out more) in bump",
            Channel::Kind::kRate, &CamberDeg<double>, &CamberDeg<Dual>},
    Channel{"bump_steer_deg_per_mm", "deg/mm",
            "d toe_deg / d travel; + = the wheel toes in as it rises", Channel::Kind::kRate,
            &ToeDeg<double>, &ToeDeg<Dual>},
    Channel{"track_rate_mm_per_mm", "mm/mm",
            "d (K·o) / d travel, the contact point's outboard motion per mm of bump; + = "
            "outboard",
            Channel::Kind::kRate, &LateralContactMm<double>, &LateralContactMm<Dual>},
};

}  // namespace

namespace {

// Appends `value` and its rate along the travel (the same evaluators, Kind::kRate).
void AppendWithRate(std::vector<Channel>& channels, Channel value, std::string rate_name,
                    std::string_view rate_unit, std::string rate_definition) {
  Channel rate = value;
  rate.name = std::move(rate_name);
  rate.unit = rate_unit;
  rate.definition = std::move(rate_definition);
  rate.kind = Channel::Kind::kRate;
  channels.push_back(std::move(value));
  channels.push_back(std::move(rate));
}

std::vector<Channel> DamperChannels(const Mechanism& mechanism) {
  std::vector<Channel> channels;
  for (std::size_t d = 0; d < mechanism.dampers().size(); ++d) {
    const std::string& name = mechanism.dampers()[d].name;
    AppendWithRate(
        channels,
        Channel{name + "_length_mm", "mm",
                "length of damper '" + name + "' from its chassis point to its lower end",
                Channel::Kind::kValue, &DamperLengthMm<double>, &DamperLengthMm<Dual>,
                Channel::kNothing, static_cast<int>(d)},
        name + "_motion_ratio", "mm/mm",
        "d " + name +
            "_length_mm / d travel: the damper's length change per mm of wheel "
            "travel; − = it shortens in bump");
    if (!mechanism.dampers()[d].rate) continue;
    channels.push_back(Channel{name + "_wheel_rate_n_per_mm", "N/mm",
                               "the spring's rate at the wheel centre: its rate × " + name +
                                   "_motion_ratio² (its preload and the ratio's change with the "
                                   "travel not counted)",
                               Channel::Kind::kFirstOrder, nullptr, &WheelRate, Channel::kNothing,
                               static_cast<int>(d)});
  }
  return channels;
}

std::vector<Channel> RockerChannels(const Mechanism& mechanism) {
  std::vector<Channel> channels;
  for (std::size_t r = 0; r < mechanism.rockers().size(); ++r) {
    const std::string& name = mechanism.rockers()[r].name;
    AppendWithRate(channels,
                   Channel{name + "_angle_deg", "deg",
                           "rotation of rocker '" + name +
                               "' about its axis from design; + = the way bump turns it at design",
                           Channel::Kind::kValue, &RockerAngleDeg<double>, &RockerAngleDeg<Dual>,
                           Channel::kNothing, static_cast<int>(r)},
                   name + "_angle_rate_deg_per_mm", "deg/mm",
                   "d " + name + "_angle_deg / d travel: the rocker's turn per mm of wheel travel");
    if (!mechanism.rockers()[r].torsion_rate) continue;
    channels.push_back(Channel{name + "_wheel_rate_n_per_mm", "N/mm",
                               "the torsion bar's rate at the wheel centre: its rate × (d " + name +
                                   " angle / d travel)² (its preload not counted)",
                               Channel::Kind::kFirstOrder, nullptr, &TorsionWheelRate,
                               Channel::kNothing, static_cast<int>(r)});
  }
  return channels;
}

}  // namespace

ChannelRegistry& ChannelRegistry::Global() {
  static ChannelRegistry* const registry = [] {
    auto* r = new ChannelRegistry;
    for (const Channel& c : kChannels) r->Add(c);
    return r;
  }();
  return *registry;
}

void ChannelRegistry::Add(Channel channel) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  const bool column_name = !channel.name.empty() && letter(channel.name.front()) &&
                           std::all_of(channel.name.begin(), channel.name.end(), [&](char c) {
                             return letter(c) || (c >= '0' && c <= '9') || c == '_';
                           });
  if (!column_name) {
    throw std::invalid_argument(
        "channel " + Quoted(channel.name) +
        ": a name of letters, digits and '_', from a letter (a CSV column)");
  }
  if (channel.unit.empty()) throw std::invalid_argument("channel " + channel.name + ": no unit");
  const bool evaluated = channel.kind == Channel::Kind::kValue
                             ? channel.value != nullptr && channel.dual != nullptr
                             : channel.dual != nullptr;
  if (!evaluated) {
    throw std::invalid_argument("channel " + channel.name +
                                ": a value channel needs both evaluators, a rate or first-order "
                                "one its Dual evaluator");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Owned& o : entries_) {
    if (o.channel.name == channel.name) {
      throw std::invalid_argument("channel " + channel.name + " is registered twice");
    }
  }
  Owned& owned = entries_.emplace_back(Owned{std::string(channel.unit), std::move(channel)});
  owned.channel.unit = owned.unit;
}

const Channel* ChannelRegistry::Find(std::string_view name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Owned& o : entries_) {
    if (o.channel.name == name) return &o.channel;
  }
  return nullptr;
}

std::vector<Channel> ChannelRegistry::All() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Channel> all;
  for (const Owned& o : entries_) all.push_back(o.channel);
  return all;
}

std::vector<Channel> KinematicChannels() { return ChannelRegistry::Global().All(); }

std::string WhyNotApplicable(const Mechanism& mechanism, const Channel& channel) {
  const auto& vehicle = mechanism.vehicle();
  if ((channel.needs & Channel::kSteeringAxis) &&
      SteeringAxisOf(mechanism) == SteeringAxisKind::kNone) {
    return channel.name +
           " needs a steering axis: two outer ball joints (two RS arms, or a strut and one RS "
           "arm) or a steering rack (for the screw axis)";
  }
  if ((channel.needs & Channel::kRack) && !mechanism.steering()) {
    return channel.name + " needs a steering rack (the steering block)";
  }
  if ((channel.needs & Channel::kVehicle) && !vehicle) {
    return channel.name + " needs the vehicle block";
  }
  if ((channel.needs & Channel::kFrontAxle) && !(vehicle && vehicle->axle == Axle::kFront)) {
    return channel.name + " needs a vehicle block with axle: front";
  }
  if ((channel.needs & Channel::kRearAxle) && !(vehicle && vehicle->axle == Axle::kRear)) {
    return channel.name + " needs a vehicle block with axle: rear";
  }
  return {};
}

std::vector<Channel> ApplicableChannels(const Mechanism& mechanism) {
  std::vector<Channel> channels;
  for (Channel& c : KinematicChannels()) {
    if (WhyNotApplicable(mechanism, c).empty()) channels.push_back(std::move(c));
  }
  for (Channel& c : RockerChannels(mechanism)) channels.push_back(std::move(c));
  for (Channel& c : DamperChannels(mechanism)) channels.push_back(std::move(c));
  return channels;
}

const Channel* FindChannel(std::string_view name) { return ChannelRegistry::Global().Find(name); }

void RequireApplies(const Mechanism& mechanism, const Channel& channel) {
  if (const std::string why = WhyNotApplicable(mechanism, channel); !why.empty()) {
    throw std::logic_error(why);
  }
}

bool NeedsDerivatives(const Mechanism& mechanism, const Channel& channel) {
  return channel.kind != Channel::Kind::kValue ||
         ((channel.needs & Channel::kSteeringAxis) &&
          SteeringAxisOf(mechanism) == SteeringAxisKind::kScrewAxis);
}

const std::vector<double>& ChannelTable::column(std::string_view name) const {
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].name == name) return columns[c];
  }
  throw std::out_of_range("no channel '" + std::string(name) + "' in the table");
}

void ChannelTable::Append(const ChannelTable& other) {
  if (other.channels.size() != channels.size()) {
    throw std::logic_error("ChannelTable::Append: the tables hold different channels");
  }
  travel.insert(travel.end(), other.travel.begin(), other.travel.end());
  rack.insert(rack.end(), other.rack.begin(), other.rack.end());
  max_residual_mm.insert(max_residual_mm.end(), other.max_residual_mm.begin(),
                         other.max_residual_mm.end());
  iterations.insert(iterations.end(), other.iterations.begin(), other.iterations.end());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    columns[c].insert(columns[c].end(), other.columns[c].begin(), other.columns[c].end());
  }
}

ChannelTable ComputeChannelTable(const Mechanism& mechanism, const SweepData& sweep,
                                 std::span<const Channel> channels) {
  // Found once: the per-position states below only read it.
  const SteeringBallJoints joints = FindSteeringBallJoints(mechanism);
  ChannelTable table;
  bool rates = false;
  for (const Channel& c : channels) {
    RequireApplies(mechanism, c);
    table.channels.push_back(c);
    rates = rates || NeedsDerivatives(mechanism, c);
  }
  if (rates && !sweep.with_velocities) {
    throw std::logic_error(
        "rate and first-order channels (and a screw axis) need a sweep with velocities");
  }
  // The reference state is the design position's (travel 0, rack 0), whatever the sweep.
  const ChannelContext context{mechanism, StateAt(mechanism, joints, mechanism.design_pose())};
  const std::size_t n = sweep.solved_count();
  table.travel.reserve(n);
  table.columns.assign(channels.size(), std::vector<double>(n));
  WheelState<Dual> moving;
  WheelState<double> state;
  for (std::size_t i = sweep.first_solved, row = 0; i <= sweep.last_solved; ++i, ++row) {
    table.travel.push_back(sweep.TravelAt(i));
    if (mechanism.steering()) table.rack.push_back(sweep.InputsAt(i)[mechanism.rack_driver()]);
    table.max_residual_mm.push_back(sweep.max_residual_mm[i]);
    table.iterations.push_back(sweep.iterations[i]);
    if (rates) {
      // One evaluation for both: the values of the Dual state are the double state.
      moving = StateAt(mechanism, joints, sweep.poses[i], sweep.derivatives[i]);
      state = ValuesOf(moving);
    } else {
      state = StateAt(mechanism, joints, sweep.poses[i]);
    }
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Channel& channel = channels[c];
      double& value = table.columns[c][row];
      switch (channel.kind) {
        case Channel::Kind::kValue:
          value = channel.value(context, state, channel.argument);
          break;
        case Channel::Kind::kRate:
          value = channel.dual(context, moving, channel.argument).v(0);
          break;
        case Channel::Kind::kFirstOrder:
          value = channel.dual(context, moving, channel.argument).a;
          break;
      }
    }
  }
  return table;
}

}  // namespace suspopt
