#include "common/sim/body_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bipedevo {

std::string PlanLeg::name() const {
  const std::string s = side == 0 ? "left" : "right";
  return pair.empty() ? s : pair + "_" + s;
}

double JointRange::from_unit(double unit) const { return min_rad + (unit + 1.0) * 0.5 * (max_rad - min_rad); }

double JointRange::to_unit(double angle) const {
  return std::clamp(2.0 * (angle - min_rad) / (max_rad - min_rad) - 1.0, -1.0, 1.0);
}

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void BodyPlan::validate() const {
  const int body_count = static_cast<int>(bodies.size());
  const int joint_count = static_cast<int>(joints.size());
  const std::string where = "body '" + name + "'";
  check(body_count > 0, where + ": no links");
  check(std::isfinite(torque_max) && torque_max > 0, where + ": the motors' torque (the joints' effort) must be positive");
  for (const PlanBody& b : bodies) {
    const std::string link = where + ", link '" + b.name + "': ";
    check(std::isfinite(b.mass.mass) && b.mass.mass > 0, link + "its mass must be positive");
    const auto& i = b.mass.inertia;
    check(std::all_of(i.begin(), i.end(), [](double v) { return std::isfinite(v); }) && i[0] > 0 && i[1] > 0 && i[2] > 0,
          link + "its inertia's diagonal (ixx, iyy, izz) must be positive");
    check(finite(b.frame) && finite(b.centre_of_mass), link + "its frame or inertial origin is not finite");
    for (const PlanShape& s : b.shapes) {
      const bool sized = s.kind == PlanShape::Kind::kBox
                             ? s.sides.x > 0 && s.sides.y > 0 && s.sides.z > 0
                             : s.radius > 0 && (s.kind == PlanShape::Kind::kSphere || s.length > 0);
      check(sized && finite(s.origin) && finite(s.link_offset), link + "a collision shape (on link '" + s.link +
                                                                    "') without a positive, finite size and origin");
    }
  }
  for (const PlanJoint& j : joints) {
    const std::string joint = where + ", joint '" + j.name + "': ";
    check(j.parent >= 0 && j.parent < body_count && j.child >= 0 && j.child < body_count && j.parent != j.child,
          joint + "does not join two of the links");
    check(finite(j.origin) && finite(j.axis1) && finite(j.axis2), joint + "its origin or axes are not finite");
    check(body(j.parent).frame + j.origin == body(j.child).frame,
          joint + "the child's frame is not the parent's plus the joint's origin");
    check(j.range1.min_rad <= j.range1.max_rad && j.range2.min_rad <= j.range2.max_rad,
          joint + "a limit's lower bound is above its upper bound");
    check(std::isfinite(j.speed1) && j.speed1 >= 0 && std::isfinite(j.speed2) && j.speed2 >= 0,
          joint + "a limit's velocity must be finite and not negative (0: no speed limit)");
    check(std::isfinite(j.torque1) && j.torque1 >= 0 && std::isfinite(j.torque2) && j.torque2 >= 0,
          joint + "a limit's effort must be finite and not negative (0: the body's torque_max)");
  }
  check(leg_count() >= 2 && leg_count() <= kMaxLegs && leg_count() % 2 == 0,
        where + ": it needs pairs of legs, 2 to " + std::to_string(kMaxLegs) + " legs, not " + std::to_string(leg_count()));
  for (int side = 0; side < leg_count(); ++side) {
    const PlanLeg& leg = legs[static_cast<std::size_t>(side)];
    const std::string limb = where + ", " + leg.name() + " leg: ";
    check(leg.side == side % 2 && leg.pair == legs[static_cast<std::size_t>(side - side % 2)].pair,
          limb + "legs must come pair by pair, left then right");
    for (int other = 0; other < side - side % 2; other += 2) {
      check(legs[static_cast<std::size_t>(other)].pair != leg.pair, limb + "two pairs named '" + leg.pair + "'");
    }
    const int first = leg.chain.empty() ? -1 : leg.chain.front();
    bool joined = !leg.chain.empty() && leg.lower > 0 && leg.lower < body_count;
    for (std::size_t k = 0; joined && k < leg.chain.size(); ++k) {
      const int j = leg.chain[k];
      joined = j >= 0 && j < joint_count &&
               joints[static_cast<std::size_t>(j)].parent == (k == 0 ? 0 : joints[static_cast<std::size_t>(leg.chain[k - 1])].child);
    }
    check(joined && joints[static_cast<std::size_t>(leg.chain.back())].child == leg.lower,
          limb + "its joints must join the trunk to its foot's link, one after the other");
    check(leg.foot_shape >= 0 && leg.foot_shape < static_cast<int>(body(leg.lower).shapes.size()),
          limb + "its foot is not a shape of its lower leg");
    const std::vector<LegAxis> own = axes(side);
    check(static_cast<int>(own.size()) <= kMaxLegJoints,
          limb + "it has " + std::to_string(own.size()) + " joint axes, more than " + std::to_string(kMaxLegJoints));
    const std::vector<LegAxis> firsts = axes(0);
    bool same = own.size() == firsts.size();
    for (std::size_t a = 0; same && a < own.size(); ++a) same = range(own[a]) == range(firsts[a]);
    check(same, limb + "its joint " + (own.size() == firsts.size() ? "limits" : "count") + " differ" +
                    (own.size() == firsts.size() ? "" : "s") + " from the " + legs[0].name() +
                    " leg's (the networks map every leg onto the same ranges)");
    if (own.size() != 3) {
      check(leg.hip == first && leg.hip_link < 0 && leg.hip_pitch < 0 &&
                std::all_of(leg.chain.begin(), leg.chain.end(),
                            [&](int j) { return joints[static_cast<std::size_t>(j)].kind == PlanJoint::Kind::kHinge; }),
            limb + "a leg of other than three axes must be a chain of hinges");
      continue;
    }
    const bool split = leg.hip_link >= 0;
    check(leg.upper > 0 && leg.upper < body_count && leg.hip >= 0 && leg.hip < joint_count && leg.knee >= 0 &&
              leg.knee < joint_count &&
              (!split || (leg.hip_link > 0 && leg.hip_link < body_count && leg.hip_pitch >= 0 && leg.hip_pitch < joint_count)),
          limb + "names links or joints that are not there");
    if (split) {
      const PlanJoint& pitch = joints[static_cast<std::size_t>(leg.hip_pitch)];
      check(hip(side).kind == PlanJoint::Kind::kHinge && hip(side).parent == 0 && hip(side).child == leg.hip_link &&
                pitch.kind == PlanJoint::Kind::kHinge && pitch.parent == leg.hip_link && pitch.child == leg.upper,
            limb + "its hip must be two revolute joints (roll, then pitch) from the trunk to the upper leg");
    } else {
      check(hip(side).kind == PlanJoint::Kind::kUniversal && hip(side).parent == 0 && hip(side).child == leg.upper,
            limb + "its hip must be two revolute joints (roll, then pitch) from the trunk to the upper leg");
    }
    check(knee(side).kind == PlanJoint::Kind::kHinge && knee(side).parent == leg.upper && knee(side).child == leg.lower,
          limb + "its knee must be a revolute joint from the upper to the lower leg");
    check(leg.chain == (split ? std::vector<int>{leg.hip, leg.hip_pitch, leg.knee} : std::vector<int>{leg.hip, leg.knee}),
          limb + "its chain must be its hip's joints and its knee");
  }
}

std::vector<LegAxis> BodyPlan::axes(int leg) const {
  std::vector<LegAxis> out;
  for (int j : legs[static_cast<std::size_t>(leg)].chain) {
    out.push_back({j, 1});
    if (joints[static_cast<std::size_t>(j)].kind == PlanJoint::Kind::kUniversal) out.push_back({j, 2});
  }
  return out;
}

const JointRange& BodyPlan::range(const LegAxis& a) const {
  const PlanJoint& j = joints[static_cast<std::size_t>(a.joint)];
  return a.axis == 1 ? j.range1 : j.range2;
}

double BodyPlan::speed(const LegAxis& a) const {
  const PlanJoint& j = joints[static_cast<std::size_t>(a.joint)];
  return a.axis == 1 ? j.speed1 : j.speed2;
}

const std::string& BodyPlan::joint_name(const LegAxis& a) const {
  const PlanJoint& j = joints[static_cast<std::size_t>(a.joint)];
  return a.axis == 1 ? j.name : j.name2;
}

std::vector<std::string> BodyPlan::axis_labels(int leg) const {
  const std::vector<LegAxis> own = axes(leg);
  std::vector<std::string> out;
  if (own.size() == 3) {
    const std::string name = legs[static_cast<std::size_t>(leg)].name();
    for (const char* joint : {"_hip_roll", "_hip_pitch", "_knee"}) out.push_back(name + joint);
  } else {
    for (const LegAxis& a : own) out.push_back(joint_name(a));
  }
  return out;
}

const JointRange& BodyPlan::hip_pitch_range(int leg) const {
  const PlanLeg& l = legs[static_cast<std::size_t>(leg)];
  return l.hip_link >= 0 ? joints[static_cast<std::size_t>(l.hip_pitch)].range1 : hip(leg).range2;
}

double BodyPlan::hip_pitch_speed(int leg) const {
  const PlanLeg& l = legs[static_cast<std::size_t>(leg)];
  return l.hip_link >= 0 ? joints[static_cast<std::size_t>(l.hip_pitch)].speed1 : hip(leg).speed2;
}

}  // namespace bipedevo
