#include "common/sim/biped_model.h"

#include <numbers>
#include <stdexcept>

#include <ode/ode.h>

namespace bipedevo {
namespace {

// A body's mass from parts given relative to a reference point, re-centred on the parts'
// common centre of mass (ODE needs the body origin at the centre of mass).
struct Part {
  dMass mass;
  Vec3 offset;  // from the reference point
};

// Returns the centre of mass relative to the reference point; `out` is about that centre.
Vec3 combine(std::initializer_list<Part> parts, PlanMass& out) {
  double total = 0;
  Vec3 c;
  for (const Part& p : parts) {
    total += p.mass.mass;
    c.x += p.mass.mass * p.offset.x;
    c.y += p.mass.mass * p.offset.y;
    c.z += p.mass.mass * p.offset.z;
  }
  c = {c.x / total, c.y / total, c.z / total};
  dMass sum;
  dMassSetZero(&sum);
  for (Part p : parts) {
    dMassTranslate(&p.mass, p.offset.x - c.x, p.offset.y - c.y, p.offset.z - c.z);
    dMassAdd(&sum, &p.mass);
  }
  // dMassTranslate keeps the matrix exactly symmetric, so these six are the whole of it.
  out = {.mass = sum.mass, .inertia = {sum.I[0], sum.I[5], sum.I[10], sum.I[1], sum.I[2], sum.I[6]}};
  return c;
}

dMass cylinder_mass(double mass, int direction, double radius, double length) {
  dMass m;
  dMassSetCylinderTotal(&m, mass, direction, radius, length);
  return m;
}

dMass sphere_mass(double mass, double radius) {
  dMass m;
  dMassSetSphereTotal(&m, mass, radius);
  return m;
}

PlanShape sphere(double radius, const std::string& link, Vec3 origin) {
  return {.kind = PlanShape::Kind::kSphere, .radius = radius, .link = link, .origin = origin};
}

PlanShape cylinder(double radius, double length, const std::string& link, Vec3 origin,
                   std::optional<Vec3> rpy = {}) {
  return {.kind = PlanShape::Kind::kCylinder, .radius = radius, .length = length, .link = link, .origin = origin, .rpy = rpy};
}

// The waist: a cylinder running laterally with a hip socket at each end.
PlanBody waist(const BipedModel& m) {
  const ModelConfig& c = m.config;
  const double half = m.waist_width_ul / 2;
  // Its centre of mass is its middle (the sockets balance): the frame.
  PlanBody body{.name = "waist", .frame = {0, 0, m.waist_height_ul}};
  combine({{cylinder_mass(m.morphology.waist_mass_um, 2, m.morphology.waist_radius_ul, m.waist_width_ul), {}},
           {sphere_mass(c.socket_mass_um, c.socket_radius_ul), {0, half, 0}},
           {sphere_mass(c.socket_mass_um, c.socket_radius_ul), {0, -half, 0}}},
          body.mass);
  body.shapes = {cylinder(m.morphology.waist_radius_ul, m.waist_width_ul, body.name, {}, Vec3{std::numbers::pi / 2, 0, 0}),
                 sphere(c.socket_radius_ul, body.name, {0, half, 0}), sphere(c.socket_radius_ul, body.name, {0, -half, 0})};
  return body;
}

// A leg segment: a vertical cylinder of the limb's length hanging from `top`, with a part at its
// lower end (`end_mass` there, `end` its shape).
PlanBody leg_segment(const BipedModel& m, const std::string& name, const Vec3& top, double mass, double radius,
                     const dMass& end_mass, PlanShape end) {
  const double length = m.limb_length_ul;
  PlanBody body{.name = name, .frame = top};
  const Vec3 com = combine({{cylinder_mass(mass, 3, radius, length), {0, 0, -length / 2}}, {end_mass, {0, 0, -length}}},
                           body.mass);
  body.centre_of_mass = {0, 0, com.z};
  body.shapes = {cylinder(radius, length, body.name, {0, 0, -length / 2}), std::move(end)};
  return body;
}

// An upper leg carries the knee socket; a lower leg ends in the foot, a cylinder whose axis runs
// sagittally, a link of its own fixed at the lower leg's end.
PlanBody upper_leg(const BipedModel& m, const std::string& side, const Vec3& hip) {
  const ModelConfig& c = m.config;
  const std::string name = side + "_upper_leg";
  return leg_segment(m, name, hip, m.morphology.upper_leg_mass_um, m.morphology.upper_leg_radius_ul,
                     sphere_mass(c.socket_mass_um, c.socket_radius_ul),
                     sphere(c.socket_radius_ul, name, {0, 0, -m.limb_length_ul}));
}

PlanBody lower_leg(const BipedModel& m, const std::string& side, const Vec3& knee) {
  const ModelConfig& c = m.config;
  PlanShape foot = cylinder(c.foot_radius_ul, c.foot_width_ul, side + "_foot", {}, Vec3{0, std::numbers::pi / 2, 0});
  foot.link_offset = {0, 0, -m.limb_length_ul};
  return leg_segment(m, side + "_lower_leg", knee, m.morphology.lower_leg_mass_um, m.morphology.lower_leg_radius_ul,
                     cylinder_mass(c.foot_mass_um, 1, c.foot_radius_ul, c.foot_width_ul), std::move(foot));
}

// Table 1's body; the joints' axes as docs/MODEL.md gives them: hip roll about -s x (positive is
// abduction on both sides), hip pitch about -y (positive swings the leg forward), knee about -y
// (flexion is negative).
BodyPlan paper_biped(const BipedModel& m) {
  BodyPlan plan{.name = "paper-biped", .torque_max = m.config.torque_max};
  plan.bodies.push_back(waist(m));
  for (Side side : kSides) {
    const std::string name = side == Side::kLeft ? "left" : "right";
    const double s = BipedModel::lateral_sign(side);
    const double y = s * m.waist_width_ul / 2;
    const Vec3 hip{0, y, m.waist_height_ul};
    const Vec3 knee{0, y, m.knee_height_ul};
    PlanLeg& leg = plan.legs.emplace_back();
    leg.side = static_cast<int>(side);
    leg.upper = static_cast<int>(plan.bodies.size());
    plan.bodies.push_back(upper_leg(m, name, hip));
    leg.lower = static_cast<int>(plan.bodies.size());
    plan.bodies.push_back(lower_leg(m, name, knee));
    leg.foot_shape = 1;
    leg.hip = static_cast<int>(plan.joints.size());
    plan.joints.push_back({.kind = PlanJoint::Kind::kUniversal,
                           .name = name + "_hip_roll",
                           .name2 = name + "_hip_pitch",
                           .between = name + "_hip",
                           .parent = 0,
                           .child = leg.upper,
                           .origin = {0, y, 0},
                           .axis1 = {-s, 0, 0},
                           .axis2 = {0, -1, 0},
                           .range1 = m.range(LegJoint::kHipRoll),
                           .range2 = m.range(LegJoint::kHipPitch)});
    leg.knee = static_cast<int>(plan.joints.size());
    plan.joints.push_back({.kind = PlanJoint::Kind::kHinge,
                           .name = name + "_knee",
                           .parent = leg.upper,
                           .child = leg.lower,
                           .origin = {0, 0, m.knee_height_ul - m.waist_height_ul},
                           .axis1 = {0, -1, 0},
                           .range1 = m.range(LegJoint::kKnee)});
    leg.chain = {leg.hip, leg.knee};
  }
  return plan;
}

}  // namespace

BipedModel BipedModel::build(const ModelConfig& config, const Morphology& morphology) {
  BipedModel model{.config = config, .morphology = morphology};
  model.limb_length_ul = config.limb_length_ul();
  model.waist_width_ul = config.waist_width_ul();
  // Upright: foot cylinder (its axis at the lower leg's end) on the ground, legs straight down.
  model.knee_height_ul = config.foot_radius_ul + model.limb_length_ul;
  model.waist_height_ul = model.knee_height_ul + model.limb_length_ul;
  model.joint_ranges[static_cast<int>(LegJoint::kHipRoll)] = {config.hip_roll_min_rad, config.hip_roll_max_rad};
  model.joint_ranges[static_cast<int>(LegJoint::kHipPitch)] = {config.hip_pitch_min_rad, config.hip_pitch_max_rad};
  model.joint_ranges[static_cast<int>(LegJoint::kKnee)] = {config.knee_min_rad, config.knee_max_rad};
  model.body = paper_biped(model);
  return model;
}

JointRange BipedModel::command_range(int axis) const {
  JointRange commanded = range(axis);
  if (leg_joints == 3 && axis == static_cast<int>(LegJoint::kKnee) && config.knee_command_overshoot_rad > 0) {
    commanded.max_rad += config.knee_command_overshoot_rad;
  }
  return commanded;
}

BipedModel BipedModel::from_plan(const ModelConfig& config, BodyPlan body) {
  body.validate();
  BipedModel model{.config = config};
  const Vec3 left_hip = body.body(body.legs[0].upper).frame;
  const Vec3 right_hip = body.body(body.legs[1].upper).frame;
  const Vec3 knee = body.body(body.knee(0).child).frame;
  model.waist_height_ul = body.bodies[0].frame.z;
  model.knee_height_ul = knee.z;
  model.limb_length_ul = left_hip.z - knee.z;
  model.waist_width_ul = left_hip.y - right_hip.y;
  const std::vector<LegAxis> axes = body.axes(0);
  model.leg_joints = static_cast<int>(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) model.joint_ranges[a] = body.range(axes[a]);
  model.body = std::move(body);
  return model;
}

}  // namespace bipedevo
