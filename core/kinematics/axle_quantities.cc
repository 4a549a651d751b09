#include "core/kinematics/axle_quantities.h"

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/kinematics/body_motion.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/geometry.h"

namespace suspopt {
namespace {

constexpr double kAtInfinity = std::numeric_limits<double>::infinity();

// What the axle's quantities read of one corner at one position.
struct CornerState {
  WheelState<Dual> wheel;
  Vec3Of<AxleJet> contact = Vec3Of<AxleJet>::Zero();
  Vec3 contact_velocity = Vec3::Zero();             // of the carrier point at K, mm/mm
  std::optional<AxleJet> bar_angle = std::nullopt;  // the bar's arm, rad, + in this side's bump
  std::optional<Vec3Of<AxleJet>> heave_end = std::nullopt;
  std::optional<Vec3Of<AxleJet>> t_bar_drop = std::nullopt;  // the T-bar drop link's lower end
  double wheel_rate = 0.0;  // N/mm: every spring of the corner at the wheel
};

CornerState StateOf(const AxleMechanism& axle, Side side, const CarrierPose& pose,
                    const PoseDerivatives& derivatives) {
  const Mechanism& m = axle.corner(side);
  CornerState s{.wheel = ComputeWheelState(m, pose, derivatives)};
  const WheelState<Dual>& w = s.wheel;
  s.contact = OnSide(w.contact, side);
  const Vec3 k(w.contact.x().a, w.contact.y().a, w.contact.z().a);
  const Vec3 c(w.center.x().a, w.center.y().a, w.center.z().a);
  s.contact_velocity = w.center_velocity + w.omega.cross(k - c);
  if (const auto& bar = axle.anti_roll_bar()) {
    s.bar_angle = OnSide(RockerAngleAt(m, bar->rocker[IndexOf(side)], w.g, w.center, w.gd), side);
  }
  if (const auto& link = axle.heave_link()) {
    s.heave_end = OnSide(BodyPointAt(m, link->ends[IndexOf(side)], w.g, w.center, w.gd), side);
  }
  if (const auto& bar = axle.t_bar()) {
    s.t_bar_drop = OnSide(BodyPointAt(m, bar->drops[IndexOf(side)], w.g, w.center, w.gd), side);
  }
  for (const DamperInfo& d : m.dampers()) {
    if (!d.rate) continue;
    const Dual length =
        (d.chassis.cast<Dual>() - BodyPointAt(m, d.end, w.g, w.center, w.gd)).norm();
    s.wheel_rate += *d.rate * DerivativeOf(length) * DerivativeOf(length);
  }
  for (std::size_t r = 0; r < m.rockers().size(); ++r) {
    const auto& rate = m.rockers()[r].torsion_rate;
    if (!rate) continue;
    const double turn = DerivativeOf(RockerAngleAt(m, static_cast<int>(r), w.g, w.center, w.gd));
    s.wheel_rate += *rate * 1e3 * kDegPerRad * turn * turn;  // N·m/deg → N·mm/rad
  }
  return s;
}

// Whether every corner has a spring with a rate (and the bar, when there is one): then the roll
// stiffness is defined.
bool HasRates(const AxleMechanism& axle) {
  for (Side side : kSides) {
    const Mechanism& m = axle.corner(side);
    bool spring = false;
    for (const DamperInfo& d : m.dampers()) spring = spring || d.rate.has_value();
    for (const RockerInfo& r : m.rockers()) spring = spring || r.torsion_rate.has_value();
    if (!spring) return false;
  }
  return (!axle.anti_roll_bar() || axle.anti_roll_bar()->rate.has_value()) &&
         (!axle.t_bar() || axle.t_bar()->rate.has_value());
}

// The T-bar's heave angle and twist (rad) as Jets along both travels at position i.
std::array<AxleJet, 2> TBarJets(const TBarInfo& bar, const AxleSweepData& data, std::size_t i,
                                const CornerState& l, const CornerState& r) {
  return TBarPoseJets<AxleJet>(bar, {*l.t_bar_drop, *r.t_bar_drop}, data.t_bar[i]);
}

// The roll centre: where the lines from each contact point normal (in front view) to its carrier
// point's velocity meet, as (height above the road line, lateral position along it from the
// contact points' midpoint, + towards the car's left); +inf for parallel lines.
std::pair<double, double> RollCentre(const AxleMechanism& axle, const CornerState& l,
                                     const CornerState& r) {
  const Vec3 left = axle.frame().Left();
  const auto front = [&](const Vec3& p) { return Eigen::Vector2d(p.dot(left), p.z()); };
  const auto value = [](const Vec3Of<AxleJet>& p) { return Vec3(p.x().a, p.y().a, p.z().a); };
  const Eigen::Vector2d kl = front(value(l.contact)), kr = front(value(r.contact));
  const Eigen::Vector2d vl = front(l.contact_velocity), vr = front(r.contact_velocity);
  const Eigen::Vector2d nl(vl.y(), -vl.x()), nr(vr.y(), -vr.x());
  Eigen::Matrix2d a;
  a << nl, -nr;
  const double det = a.determinant();
  if (!(std::abs(det) > 1e-12 * nl.norm() * nr.norm())) return {kAtInfinity, kAtInfinity};
  const Eigen::Vector2d centre = kl + nl * a.partialPivLu().solve(kr - kl)(0);
  const Eigen::Vector2d along = (kl - kr).normalized();  // towards the left
  Eigen::Vector2d up(-along.y(), along.x());
  if (up.y() < 0.0) up = -up;
  const Eigen::Vector2d from = centre - 0.5 * (kl + kr);
  return {from.dot(up), from.dot(along)};
}

AxleColumn Column(std::string name, std::string unit, std::string definition) {
  return AxleColumn{
      .name = std::move(name), .unit = std::move(unit), .definition = std::move(definition)};
}

}  // namespace

AxleJet OnSide(const Dual& x, Side side) {
  AxleJet y(x.a);
  y.v(static_cast<int>(IndexOf(side))) = x.v(0);
  return y;
}
Vec3Of<AxleJet> OnSide(const Vec3Of<Dual>& v, Side side) {
  return Vec3Of<AxleJet>(OnSide(v.x(), side), OnSide(v.y(), side), OnSide(v.z(), side));
}

RoadLine RoadOf(const FrameConvention& frame, const Vec3Of<AxleJet>& left_contact,
                const Vec3Of<AxleJet>& right_contact) {
  const Vec3 left = frame.Left();
  const AxleJet yl = left_contact.dot(left.cast<AxleJet>());
  const AxleJet yr = right_contact.dot(left.cast<AxleJet>());
  const AxleJet zl = left_contact.z(), zr = right_contact.z();
  return RoadLine{
      .roll = atan2(zr - zl, yl - yr), .heave = zl + (zr - zl) * yl / (yl - yr), .track = yl - yr};
}

const AxleColumn& AxleTable::column(std::string_view name) const {
  for (const AxleColumn& c : columns) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("the axle's table has no column " + std::string(name));
}

std::vector<AxleColumn> AxleQuantityColumns(const AxleMechanism& axle) {
  // The road's and the roll centre's columns, after the inputs.
  static constexpr std::array<std::array<const char*, 3>, 5> kRoad{{
      {"roll_deg", "deg",
       "the body's roll from design, from the contact points' line in front view; + = the body's "
       "left side rises"},
      {"heave_mm", "mm",
       "the contact points' line at the centre plane, from design; + = bump (the body comes down "
       "to the road)"},
      {"track_mm", "mm", "the contact points' lateral distance"},
      {"roll_centre_height_mm", "mm",
       "where the corners' lines from K normal to its velocity meet, above the contact points' "
       "line (inf: parallel)"},
      {"roll_centre_lateral_mm", "mm",
       "the same point along the contact points' line from their midpoint; + = towards the car's "
       "left"},
  }};
  std::vector<AxleColumn> columns;
  columns.push_back(Column("travel_mm_left", "mm", "the left wheel's travel, + = bump"));
  columns.push_back(Column("travel_mm_right", "mm", "the right wheel's travel, + = bump"));
  if (axle.steers()) {
    columns.push_back(Column("rack_mm", "mm",
                             "the rack, + along the left corner's steering direction (both "
                             "corners' rack_mm: their own signs)"));
  }
  for (const auto& [name, unit, definition] : kRoad)
    columns.push_back(Column(name, unit, definition));
  // A quantity of both corners and its exact derivative along each wheel's travel.
  const auto with_rates = [&](const std::string& name, const std::string& unit,
                              const std::string& rate_stem, const std::string& definition) {
    columns.push_back(Column(name, unit, definition));
    for (Side side : kSides) {
      columns.push_back(Column(
          rate_stem + std::string(SuffixOf(side)), unit + "/mm",
          "d " + name + " / d travel of the " + std::string(NameOf(side)) + " wheel, exact"));
    }
  };
  if (const auto& bar = axle.anti_roll_bar()) {
    with_rates(bar->name + "_twist_deg", "deg", bar->name + "_twist_rate_deg_per_mm",
               "the bar's twist: left arm's angle − right arm's, each + in its side's bump; + = "
               "the left wheel up relative to the right");
  }
  if (const auto& bar = axle.t_bar()) {
    with_rates(bar->name + "_twist_deg", "deg", bar->name + "_twist_rate_deg_per_mm",
               "the T-bar's turn about its stem from design; + = the left wheel up relative to "
               "the right");
    with_rates(bar->name + "_heave_angle_deg", "deg", bar->name + "_heave_angle_rate_deg_per_mm",
               "the T-bar's turn about the lateral axis through its pivot from design; + = both "
               "wheels up (bump)");
  }
  if (const auto& link = axle.heave_link()) {
    with_rates(link->name + "_length_mm", "mm", link->name + "_length_rate_mm_per_mm",
               "the heave link's length, end to end");
  }
  if (HasRates(axle)) {
    columns.push_back(Column("roll_stiffness_nm_per_deg", "N·m/deg",
                             "d (roll moment) / d roll_deg at constant heave: the springs' wheel "
                             "rates and the bar's rate, exact (preloads not counted)"));
  }
  return columns;
}

namespace {

// The T-bar's signs, fixed at design: + twist as the left wheel rises against the right, + heave
// angle as both rise.
struct TBarSenses {
  double twist = 1.0;
  double heave = 1.0;
};

TBarSenses TBarSensesAt(const TBarInfo& bar, const AxleSweepData& data, std::size_t design,
                        const CornerState& l0, const CornerState& r0) {
  const std::array<AxleJet, 2> q = TBarJets(bar, data, design, l0, r0);
  return {.twist = q[1].v(0) - q[1].v(1) < 0.0 ? -1.0 : 1.0,
          .heave = q[0].v(0) + q[0].v(1) < 0.0 ? -1.0 : 1.0};
}

// d (roll moment) / d roll_deg at constant heave, N·m/deg: the springs' wheel rates and the bars'
// rates along the pure roll direction; `twist` and `t_bar_twist` in deg, their derivatives per mm
// of each wheel's travel.
double RollStiffness(const AxleMechanism& axle, const RoadLine& road, const CornerState& l,
                     const CornerState& r, const AxleJet& twist, const AxleJet& t_bar_twist) {
  // The pure roll direction (dz_left, dz_right) per degree at constant heave.
  Eigen::Matrix2d a;
  a << road.roll.v(0) * kDegPerRad, road.roll.v(1) * kDegPerRad, road.heave.v(0), road.heave.v(1);
  const Eigen::Vector2d dz = a.partialPivLu().solve(Eigen::Vector2d(1.0, 0.0));
  // Springs: Σ k dz² in N·mm/deg² is d²U/dφ²; the moment per radian is 180/π times that.
  double stiffness =
      (l.wheel_rate * dz(0) * dz(0) + r.wheel_rate * dz(1) * dz(1)) * kDegPerRad * 1e-3;
  if (const auto& bar = axle.anti_roll_bar()) {
    const double turn = twist.v(0) * dz(0) + twist.v(1) * dz(1);  // deg of twist per deg
    stiffness += *bar->rate * turn * turn;
  }
  if (const auto& bar = axle.t_bar()) {
    const double turn = t_bar_twist.v(0) * dz(0) + t_bar_twist.v(1) * dz(1);
    stiffness += *bar->rate * turn * turn;
  }
  return stiffness;
}

// Appends the axle's own quantities at position i (left state l, right r) to `columns`, in the
// order of AxleQuantityColumns.
void PutAxleRow(const AxleMechanism& axle, const AxleSweepData& data, std::size_t i,
                const CornerState& l, const CornerState& r, const RoadLine& road0,
                const TBarSenses& senses, std::vector<AxleColumn>* columns) {
  const RoadLine road = RoadOf(axle.frame(), l.contact, r.contact);
  std::size_t c = 0;
  const auto put = [&](double v) { (*columns)[c++].values.push_back(v); };
  const auto put_rates = [&](const AxleJet& x) {
    put(x.a);
    put(x.v(0));
    put(x.v(1));
  };
  const AxleInput& input = data.path.positions[i];
  put(input.travel_left_mm);
  put(input.travel_right_mm);
  if (axle.steers()) put(input.rack_mm);
  put((road.roll.a - road0.roll.a) * kDegPerRad);
  put(road.heave.a - road0.heave.a);
  put(road.track.a);
  const auto [height, lateral] = RollCentre(axle, l, r);
  put(height);
  put(lateral);
  AxleJet twist(0.0);
  if (axle.anti_roll_bar()) {
    twist = (*l.bar_angle - *r.bar_angle) * kDegPerRad;
    put_rates(twist);
  }
  AxleJet t_bar_twist(0.0);
  if (const auto& t_bar = axle.t_bar()) {
    const std::array<AxleJet, 2> q = TBarJets(*t_bar, data, i, l, r);
    t_bar_twist = q[1] * (senses.twist * kDegPerRad);
    put_rates(t_bar_twist);
    put_rates(q[0] * (senses.heave * kDegPerRad));
  }
  if (axle.heave_link()) put_rates((*l.heave_end - *r.heave_end).norm());
  if (HasRates(axle)) put(RollStiffness(axle, road, l, r, twist, t_bar_twist));
}

// Appends each corner's own channel columns (suffixed _left, _right) over the axle's solved rows.
void AppendCornerColumns(const AxleMechanism& axle, const AxleSweepData& data, AxleTable* table) {
  const std::size_t n = data.solved_count();
  for (Side side : kSides) {
    const Mechanism& m = axle.corner(side);
    const SweepData& sweep = data.corners[IndexOf(side)];
    const ChannelTable corner = ComputeChannelTable(m, sweep, ApplicableChannels(m));
    const std::size_t offset = data.first_solved - sweep.first_solved;
    const std::string suffix(SuffixOf(side));
    const auto add = [&](std::string name, std::string unit, std::string definition,
                         const auto& values) {
      AxleColumn column = Column(std::move(name) + suffix, std::move(unit),
                                 "the " + std::string(NameOf(side)) + " corner's: " + definition);
      column.values.assign(values.begin() + static_cast<long>(offset),
                           values.begin() + static_cast<long>(offset + n));
      table->columns.push_back(std::move(column));
    };
    // Its travel is the axle's travel_mm_left or _right already.
    if (m.steering()) add("rack_mm", "mm", "its rack's value (its own sign)", corner.rack);
    add("max_residual_mm", "mm", "Newton's largest residual", corner.max_residual_mm);
    add("iterations", "", "Newton's iterations", corner.iterations);
    for (std::size_t k = 0; k < corner.channels.size(); ++k) {
      const Channel& ch = corner.channels[k];
      add(ch.name, std::string(ch.unit), ch.definition, corner.columns[k]);
    }
  }
}

}  // namespace

AxleTable ComputeAxleTable(const AxleMechanism& axle, const AxleSweepData& data) {
  if (!data.design_solved()) throw std::logic_error("ComputeAxleTable: the design did not solve");
  for (const SweepData& sweep : data.corners) {
    if (!sweep.with_velocities)
      throw std::logic_error("ComputeAxleTable: a sweep without velocities");
  }
  AxleTable table;
  table.columns = AxleQuantityColumns(axle);
  for (AxleColumn& c : table.columns) c.values.reserve(data.solved_count());
  const auto state = [&](Side side, std::size_t i) {
    const SweepData& sweep = data.corners[IndexOf(side)];
    return StateOf(axle, side, sweep.poses[i], sweep.derivatives[i]);
  };
  const std::size_t design = data.path.design_index;
  const CornerState l0 = state(Side::kLeft, design), r0 = state(Side::kRight, design);
  const RoadLine road0 = RoadOf(axle.frame(), l0.contact, r0.contact);
  const TBarSenses senses =
      axle.t_bar() ? TBarSensesAt(*axle.t_bar(), data, design, l0, r0) : TBarSenses{};
  for (std::size_t i = data.first_solved; i <= data.last_solved; ++i) {
    PutAxleRow(axle, data, i, state(Side::kLeft, i), state(Side::kRight, i), road0, senses,
               &table.columns);
  }
  AppendCornerColumns(axle, data, &table);
  return table;
}

}  // namespace suspopt
