// A body as data, shaped as URDF has it: rigid bodies (a link and the links fixed to it) with
// their masses, collision shapes and frames, and the joints between them, in the order a
// BipedWorld creates them in ODE. Made from the paper's biped (BipedModel::build) or read from a
// URDF file (urdf_body.h); the world derives every ODE number from it by the same sums, so a body
// written to URDF and read back is the same body, bit for bit.
//
// The topology: a trunk and pairs of legs (one pair for the paper's biped, two for a quadruped, up
// to kMaxLegs legs), every leg on the trunk, each a chain of joints ending in a foot shape. The
// paper's leg has three axes: a hip (universal: roll, then pitch, or two hinges around a hip link)
// and a knee (hinge). A leg of any other number of axes (1 to kMaxLegJoints: a humanoid's hip yaw,
// roll, pitch, knee and ankle) is a chain of hinges, every link between them a body.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace bipedevo {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};
[[nodiscard]] inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[nodiscard]] inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

struct JointRange {
  double min_rad = 0;
  double max_rad = 0;
  friend bool operator==(const JointRange&, const JointRange&) = default;
  // Network output / initial-command gene in [-1, 1] -> desired angle in the range.
  [[nodiscard]] double from_unit(double unit) const;
  // Angle -> proprioceptive sensor value in [-1, 1] (clamped: stops are soft).
  [[nodiscard]] double to_unit(double angle) const;
};

// A rigid body's mass about its centre of mass, as ODE's dMass keeps it.
struct PlanMass {
  double mass = 0;
  // I11, I22, I33, I12, I13, I23 (URDF: ixx, iyy, izz, ixy, ixz, iyz), body axes.
  std::array<double, 6> inertia{};
  friend bool operator==(const PlanMass&, const PlanMass&) = default;
};

// One collision shape: a sphere, a cylinder (axis its local z) or a box, on a link of its body.
struct PlanShape {
  enum class Kind { kSphere, kCylinder, kBox };
  Kind kind = Kind::kSphere;
  double radius = 0;  // spheres and cylinders
  double length = 0;  // cylinders
  Vec3 sides{};       // boxes
  std::string link;   // the URDF link it is on: the body's own, or one fixed to it
  Vec3 link_offset{}; // that link's frame from the body's frame (the fixed joints' origins)
  Vec3 origin{};      // in that link's frame
  // Orientation in that link's frame: URDF's roll, pitch, yaw (about the fixed x, y, z axes),
  // radians; none: the link's own axes.
  std::optional<Vec3> rpy;
  friend bool operator==(const PlanShape&, const PlanShape&) = default;
};

struct PlanBody {
  std::string name;        // its URDF link
  Vec3 frame{};            // the link's frame at the start, world (bodies start unrotated)
  Vec3 centre_of_mass{};   // from the frame (URDF: the inertial origin)
  PlanMass mass;
  std::vector<PlanShape> shapes;
  friend bool operator==(const PlanBody&, const PlanBody&) = default;

  // Where ODE puts the body, and a shape from the body's centre of mass.
  [[nodiscard]] Vec3 position() const { return frame + centre_of_mass; }
  [[nodiscard]] Vec3 offset(const PlanShape& shape) const { return (shape.link_offset + shape.origin) - centre_of_mass; }
};

// A knee (kHinge: axis 1) or a hip (kUniversal: axis 1 on the parent, axis 2 on the child; in
// URDF two revolute joints with a link between them that has no mass and no shape). A hip whose
// link between has a mass (a real robot's hip link) is two hinges with that link a body between.
struct PlanJoint {
  enum class Kind { kUniversal, kHinge };
  Kind kind = Kind::kHinge;
  std::string name;     // the (first) URDF joint
  std::string name2;    // universal: the second URDF joint
  std::string between;  // universal: the link between them
  int parent = 0, child = 0;  // indices into BodyPlan::bodies
  Vec3 origin{};              // the child's frame from the parent's (the anchor is the child's frame)
  Vec3 axis1{}, axis2{};      // world frame, at the start
  JointRange range1, range2;  // the stops about axis 1 and axis 2
  // The motors' speed limits about axis 1 and axis 2, rad/s (URDF: the limit's velocity); 0: none,
  // the paper's motor (Eq. 1).
  double speed1 = 0, speed2 = 0;
  // The motors' torque ceilings about axis 1 and axis 2 (URDF: the limit's effort) when a body's
  // joints differ; 0: the body's torque_max, as every joint of a body whose efforts are all one.
  double torque1 = 0, torque2 = 0;
  // The angles the joint starts at, about axis 1 and axis 2 (URDF: 0, or the limit nearest it when
  // 0 is outside the limits, as a real robot's knee that cannot straighten). The world is built in
  // the pose where every angle is 0, then turned to these (BipedWorld).
  double start1 = 0, start2 = 0;
  // Axes without stops (URDF: a continuous joint); the networks then map onto -pi..pi (range1/2).
  bool continuous1 = false, continuous2 = false;
  [[nodiscard]] double torque(int axis, double body_torque) const {
    const double own = axis == 1 ? torque1 : torque2;
    return own > 0 ? own : body_torque;
  }
  friend bool operator==(const PlanJoint&, const PlanJoint&) = default;
};

inline constexpr int kMaxLegs = 6;
// The most joint axes a leg may have.
inline constexpr int kMaxLegJoints = 6;

// One joint axis of a leg: axis 1 or 2 of joint `joint` (index into BodyPlan::joints).
struct LegAxis {
  int joint = 0;
  int axis = 1;
  friend bool operator==(const LegAxis&, const LegAxis&) = default;
};

// One leg: its bodies, its joints and its foot (a shape of the lower body).
struct PlanLeg {
  int upper = 0, lower = 0;  // body indices: the knee's parent; the foot's body (the paper's leg: the knee's child)
  int hip = 0, knee = 0;     // joint indices (a hip of two hinges: hip is the roll, from the trunk;
                             // a chain: its first joint, and the one nearest halfway down the leg)
  int hip_link = -1;         // a hip of two hinges: the body between them; -1: one universal joint
  int hip_pitch = -1;        // a hip of two hinges: the pitch's joint index, to the upper body
  // The leg's joints from the trunk to the foot's body, in the order their axes are the networks'
  // (the paper's leg: hip, knee; with a hip link: hip, hip_pitch, knee; a chain: every hinge).
  std::vector<int> chain;
  int foot_shape = 0;        // index into the lower body's shapes
  int side = 0;              // 0 left, 1 right
  std::string pair;          // the pair of mirrored legs it belongs to ("" for the paper's biped)
  friend bool operator==(const PlanLeg&, const PlanLeg&) = default;
  // "left", "right", or the pair's name and the side ("front_left").
  [[nodiscard]] std::string name() const;
};

struct BodyPlan {
  std::string name;
  std::vector<PlanBody> bodies;  // bodies[0] is the trunk (the waist), its frame where it starts
  std::vector<PlanJoint> joints;
  // Pair by pair, left then right: leg i is pair i / 2, side i % 2 (the biped: left, right).
  std::vector<PlanLeg> legs;
  // Whose joint angles the file gives (its axes, limits and start): URDF's, where a joint at +q has
  // turned its child by q right-handed about the axis, or ODE's (the project's bodies before this
  // choice existed), where a hinge reads the opposite sign. The plan keeps ODE's: a URDF file's
  // axes are read negated, which makes ODE's angle the file's.
  bool urdf_joint_angles = false;
  double torque_max = 0;          // every motor's torque ceiling (URDF: the joints' effort; the
                                  // largest where they differ, each joint then carrying its own)
  friend bool operator==(const BodyPlan&, const BodyPlan&) = default;

  [[nodiscard]] const PlanJoint& hip(int leg) const { return joints[static_cast<std::size_t>(legs[static_cast<std::size_t>(leg)].hip)]; }
  [[nodiscard]] const PlanJoint& knee(int leg) const { return joints[static_cast<std::size_t>(legs[static_cast<std::size_t>(leg)].knee)]; }
  // The hip pitch's stops and speed limit: axis 2 of a universal hip, or its second hinge's.
  [[nodiscard]] const JointRange& hip_pitch_range(int leg) const;
  [[nodiscard]] double hip_pitch_speed(int leg) const;
  [[nodiscard]] int leg_count() const { return static_cast<int>(legs.size()); }
  // A leg's joint axes, trunk to foot (the paper's leg: hip roll, hip pitch, knee).
  [[nodiscard]] std::vector<LegAxis> axes(int leg) const;
  // How many joint axes each leg has (every leg the same): 3 for the paper's leg.
  [[nodiscard]] int leg_joints() const { return legs.empty() ? 3 : static_cast<int>(axes(0).size()); }
  // An axis's stops and speed limit, and its URDF joint's name.
  [[nodiscard]] const JointRange& range(const LegAxis& a) const;
  [[nodiscard]] double speed(const LegAxis& a) const;
  [[nodiscard]] const std::string& joint_name(const LegAxis& a) const;
  // What traces and replays call a leg's axes: the paper's leg's LEG_hip_roll, LEG_hip_pitch and
  // LEG_knee (LEG its name()), any other leg's its URDF joints' names.
  [[nodiscard]] std::vector<std::string> axis_labels(int leg) const;
  [[nodiscard]] int pairs() const { return leg_count() / 2; }
  [[nodiscard]] const PlanBody& body(int index) const { return bodies[static_cast<std::size_t>(index)]; }
  // Throws std::invalid_argument naming what is wrong: a joint or leg naming bodies that are not
  // there, a body without positive mass and inertia, a shape without size, a child's frame that is
  // not its parent's plus the joint's origin, a leg whose joints do not join its bodies, a limit
  // whose lower bound is above its upper bound, legs not in pairs (left, right) or more than kMaxLegs,
  // legs whose axes differ in number or limits.
  void validate() const;
};

}  // namespace bipedevo
