#include <yaml-cpp/yaml.h>

#include <ostream>
#include <sstream>
#include <string>

#include "core/common/names.h"
#include "core/io/mechanism_file.h"

// The mechanism file written from a description: the reader's inverse (a round trip gives the
// same description), in the order docs/mechanism-file.md gives.
namespace suspopt {

std::string MechanismFileText(const MechanismDescription& description, std::string_view comment) {
  std::ostringstream out;
  WriteMechanismFile(description, out, comment);
  return out.str();
}

namespace {

// The mechanism file's blocks, each written by one member in the file's order (docs/mechanism-
// file.md), through one yaml-cpp emitter.
class MechanismEmitter {
 public:
  explicit MechanismEmitter(std::string_view comment) {
    e_.SetDoublePrecision(12);
    // The emitter starts every line of a comment with '#': text cannot escape into the document.
    if (!comment.empty()) e_ << YAML::Comment(OneLine(comment));
  }

  std::string Text(const MechanismDescription& d) {
    e_ << YAML::BeginMap;
    e_ << YAML::Key << "name" << YAML::Value << d.name;
    e_ << YAML::Key << "frame" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
       << YAML::Value << std::string(d.frame.XWord()) << YAML::Key << "y" << YAML::Value
       << std::string(d.frame.YWord()) << YAML::EndMap;
    Wheel(d.wheel);
    Carrier(d);
    Links(d.links);
    e_ << YAML::Key << "travel" << YAML::Value;
    Range(d.travel);
    if (d.steering) Steering(*d.steering);
    if (!d.rockers.empty()) Rockers(d.rockers);
    if (!d.dampers.empty()) Dampers(d.dampers);
    if (d.vehicle) Vehicle(*d.vehicle);
    if (d.synthesis) Synthesis(*d.synthesis);
    if (d.axle) Axle(*d.axle);
    e_ << YAML::EndMap;
    return e_.c_str();
  }

 private:
  void Point(const Vec3& p) {
    e_ << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z() << YAML::EndSeq;
  }
  void Range(const TravelRange& t) {
    e_ << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << t.from << YAML::Key
       << "to" << YAML::Value << t.to << YAML::Key << "step" << YAML::Value << t.step
       << YAML::EndMap;
  }
  void Wheel(const WheelDescription& wheel) {
    e_ << YAML::Key << "wheel" << YAML::Value << YAML::BeginMap;
    e_ << YAML::Key << "center" << YAML::Value;
    Point(wheel.center);
    if (wheel.axis_point) {
      e_ << YAML::Key << "axis_point" << YAML::Value;
      Point(*wheel.axis_point);
    }
    if (wheel.static_angles) {
      e_ << YAML::Key << "static" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
         << "camber" << YAML::Value << wheel.static_angles->camber_deg << YAML::Key << "toe"
         << YAML::Value << wheel.static_angles->toe_deg << YAML::EndMap;
    }
    e_ << YAML::Key << "radius" << YAML::Value << wheel.radius << YAML::EndMap;
  }
  void Carrier(const MechanismDescription& d) {
    e_ << YAML::Key << "carrier" << YAML::Value << YAML::BeginMap;
    for (const CarrierPoint& c : d.carrier) {
      e_ << YAML::Key << c.name << YAML::Value;
      Point(c.position);
    }
    e_ << YAML::EndMap;
    if (!d.reference_point.empty()) {
      e_ << YAML::Key << "reference_point" << YAML::Value << d.reference_point;
    }
  }
  void Links(const std::vector<Link>& links) {
    e_ << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
    for (const Link& link : links) {
      e_ << YAML::BeginMap << YAML::Key << "name" << YAML::Value << link.name << YAML::Key << "type"
         << YAML::Value << std::string(link.type()) << YAML::Key << "chassis" << YAML::Value
         << YAML::BeginMap;
      for (const ChassisJoint& joint : link.chassis) {
        e_ << YAML::Key << joint.name << YAML::Value;
        Point(joint.position);
      }
      e_ << YAML::EndMap << YAML::Key << "carrier" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const std::string& name : link.carrier) e_ << name;
      e_ << YAML::EndSeq << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
  void Steering(const SteeringDescription& steering) {
    e_ << YAML::Key << "steering" << YAML::Value << YAML::BeginMap << YAML::Key << "joint"
       << YAML::Value << steering.joint << YAML::Key << "direction" << YAML::Value;
    Point(steering.direction);
    e_ << YAML::Key << "travel" << YAML::Value;
    Range(steering.travel);
    e_ << YAML::EndMap;
  }
  void Rockers(const std::vector<RockerDescription>& rockers) {
    e_ << YAML::Key << "rockers" << YAML::Value << YAML::BeginSeq;
    for (const RockerDescription& rocker : rockers) {
      e_ << YAML::BeginMap << YAML::Key << "name" << YAML::Value << rocker.name << YAML::Key
         << "axis" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      Point(rocker.axis[0]);
      Point(rocker.axis[1]);
      e_ << YAML::EndSeq << YAML::Key << "rod" << YAML::Value << YAML::Flow << YAML::BeginMap
         << YAML::Key << "on" << YAML::Value << rocker.rod.on << YAML::Key << "point"
         << YAML::Value;
      Point(rocker.rod.point);
      e_ << YAML::Key << "rocker_point" << YAML::Value;
      Point(rocker.rod.rocker_point);
      e_ << YAML::EndMap;
      if (rocker.torsion_rate) {
        e_ << YAML::Key << "torsion_rate" << YAML::Value << *rocker.torsion_rate;
      }
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
  void Dampers(const std::vector<DamperDescription>& dampers) {
    e_ << YAML::Key << "dampers" << YAML::Value << YAML::BeginSeq;
    for (const DamperDescription& damper : dampers) {
      e_ << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << damper.name
         << YAML::Key << "chassis" << YAML::Value;
      Point(damper.chassis);
      e_ << YAML::Key << "on" << YAML::Value << damper.on << YAML::Key << "point" << YAML::Value;
      Point(damper.point);
      if (damper.rate) e_ << YAML::Key << "rate" << YAML::Value << *damper.rate;
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
  void Vehicle(const VehicleDescription& v) {
    e_ << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap << YAML::Key << "axle"
       << YAML::Value << (v.axle == Axle::kFront ? "front" : "rear") << YAML::Key << "wheelbase"
       << YAML::Value << v.wheelbase << YAML::Key << "cg_height" << YAML::Value << v.cg_height
       << YAML::Key << "brake_front_fraction" << YAML::Value << v.brake_front_fraction << YAML::Key
       << "drive_front_fraction" << YAML::Value << v.drive_front_fraction;
    if (v.track) e_ << YAML::Key << "track" << YAML::Value << *v.track;
    e_ << YAML::EndMap;
  }
  void Synthesis(const SynthesisDescription& s) {
    e_ << YAML::Key << "synthesis" << YAML::Value << YAML::BeginMap;
    e_ << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, q] : s.scales) e_ << YAML::Key << name << YAML::Value << q;
    e_ << YAML::EndMap;
    if (s.default_half_width || !s.joint_envelopes.empty()) Envelopes(s);
    e_ << YAML::EndMap;
  }
  void Envelopes(const SynthesisDescription& s) {
    e_ << YAML::Key << "envelope" << YAML::Value << YAML::BeginMap;
    if (s.default_half_width) {
      e_ << YAML::Key << "default" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
         << "half_width" << YAML::Value;
      Point(*s.default_half_width);
      e_ << YAML::EndMap;
    }
    for (const auto& [id, envelope] : s.joint_envelopes) {
      e_ << YAML::Key << id << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (envelope.half_width) {
        e_ << YAML::Key << "half_width" << YAML::Value;
        Point(*envelope.half_width);
      } else {
        e_ << YAML::Key << "min" << YAML::Value;
        Point(envelope.box->min);
        e_ << YAML::Key << "max" << YAML::Value;
        Point(envelope.box->max);
      }
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndMap;
  }
  void BodyPoint(const char* key, const BodyPointDescription& end) {
    e_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "on"
       << YAML::Value << end.on << YAML::Key << "point" << YAML::Value;
    Point(end.point);
    e_ << YAML::EndMap;
  }
  // A bar's sides (each `end_key`, where the drop link meets it, and the drop link) and rate,
  // which a U-bar and a T-bar share; closes the bar's map.
  template <class Bar, class EndOf>
  void BarSides(const Bar& bar, const char* end_key, const EndOf& end_of) {
    const auto side = [&](const char* key, const auto& s) {
      e_ << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << end_key
         << YAML::Value;
      Point(end_of(s));
      BodyPoint("drop_link", s.drop);
      e_ << YAML::EndMap;
    };
    side("left", bar.left);
    if (bar.right) side("right", *bar.right);
    if (bar.rate) e_ << YAML::Key << "rate" << YAML::Value << *bar.rate;
    e_ << YAML::EndMap;
  }
  void Axle(const AxleDescription& a) {
    e_ << YAML::Key << "axle" << YAML::Value << YAML::BeginMap << YAML::Key << "right"
       << YAML::Value << a.right_file.value_or("mirror");
    if (const auto& bar = a.anti_roll_bar) {
      e_ << YAML::Key << "anti_roll_bar" << YAML::Value << YAML::BeginMap << YAML::Key << "name"
         << YAML::Value << bar->name << YAML::Key << "axis" << YAML::Value << YAML::Flow
         << YAML::BeginSeq;
      Point(bar->axis[0]);
      Point(bar->axis[1]);
      e_ << YAML::EndSeq;
      BarSides(*bar, "arm", [](const AntiRollBarSide& s) { return s.arm; });
    }
    if (const auto& bar = a.t_bar) {
      e_ << YAML::Key << "t_bar" << YAML::Value << YAML::BeginMap << YAML::Key << "name"
         << YAML::Value << bar->name << YAML::Key << "pivot" << YAML::Value;
      Point(bar->pivot);
      BarSides(*bar, "end", [](const TBarSide& s) { return s.end; });
    }
    if (const auto& link = a.heave_link) {
      e_ << YAML::Key << "heave_link" << YAML::Value << YAML::BeginMap << YAML::Key << "name"
         << YAML::Value << link->name;
      BodyPoint("left", link->left);
      if (link->right) BodyPoint("right", *link->right);
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndMap;
  }

  YAML::Emitter e_;
};

}  // namespace

void WriteMechanismFile(const MechanismDescription& d, std::ostream& out,
                        std::string_view comment) {
  out << MechanismEmitter(comment).Text(d) << "\n";
}

}  // namespace suspopt
