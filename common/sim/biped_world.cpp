#include "common/sim/biped_world.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace bipedevo {
namespace {

// A body's mass from parts given relative to a reference point, re-centred on the parts'
// common centre of mass (ODE needs the body origin at the centre of mass).
struct Part {
  dMass mass;
  Vec3 offset;  // from the reference point
};

// Returns the centre of mass relative to the reference point; `out` is about that centre.
Vec3 combine(std::initializer_list<Part> parts, dMass& out) {
  double total = 0;
  Vec3 c;
  for (const Part& p : parts) {
    total += p.mass.mass;
    c.x += p.mass.mass * p.offset.x;
    c.y += p.mass.mass * p.offset.y;
    c.z += p.mass.mass * p.offset.z;
  }
  c = {c.x / total, c.y / total, c.z / total};
  dMassSetZero(&out);
  for (Part p : parts) {
    dMassTranslate(&p.mass, p.offset.x - c.x, p.offset.y - c.y, p.offset.z - c.z);
    dMassAdd(&out, &p.mass);
  }
  out.c[0] = out.c[1] = out.c[2] = 0;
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

Vec3 to_vec(const dReal* v) { return {v[0], v[1], v[2]}; }

}  // namespace

BipedWorld::BipedWorld(const BipedModel& model) : model_(&model), softness_(constraint_softness(model.config)) {
  ensure_ode_ready_for_this_thread();
  const ModelConfig& c = model.config;
  threading_.reset(dThreadingAllocateSelfThreadedImplementation());
  world_.reset(dWorldCreate());
  dWorldSetStepThreadingImplementation(world_.get(), dThreadingImplementationGetFunctions(threading_.get()),
                                       threading_.get());
  contacts_.reset(dJointGroupCreate(0));
  ground_.reset(dCreatePlane(nullptr, 0, 0, 1, 0));
  dWorldSetGravity(world_.get(), 0, 0, -c.gravity_ul_per_s2);
  dWorldSetERP(world_.get(), softness_.world_erp);
  dWorldSetCFM(world_.get(), softness_.world_cfm);
  dWorldSetContactSurfaceLayer(world_.get(), c.contact_surface_layer_ul);
  dWorldSetQuickStepNumIterations(world_.get(), c.quickstep_iterations);
  if (c.linear_damping > 0) dWorldSetLinearDamping(world_.get(), c.linear_damping);
  if (c.angular_damping > 0) dWorldSetAngularDamping(world_.get(), c.angular_damping);
  // Bodies never sleep: a standing biped must stay simulated.
  dWorldSetAutoDisableFlag(world_.get(), 0);

  waist_ = make_waist();
  for (Side side : kSides) legs_[static_cast<int>(side)] = make_leg(side, waist_);
  contact_buffer_.resize(static_cast<std::size_t>(c.max_contacts_per_geom));
  bodies_ = {waist_, legs_[0].upper, legs_[0].lower, legs_[1].upper, legs_[1].lower};
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    dMass mass;
    dBodyGetMass(bodies_[b], &mass);
    body_mass_[b] = mass.mass;
    total_mass_ += mass.mass;
  }
}

dGeomID BipedWorld::attach_geom(GeomHandle geom, dBodyID body, const Vec3& offset, const dMatrix3* rotation) {
  dGeomSetBody(geom.get(), body);
  dGeomSetOffsetPosition(geom.get(), offset.x, offset.y, offset.z);
  if (rotation != nullptr) dGeomSetOffsetRotation(geom.get(), *rotation);
  geoms_.push_back(std::move(geom));
  return geoms_.back().get();
}

dBodyID BipedWorld::make_waist() {
  const BipedModel& m = *model_;
  const ModelConfig& c = m.config;
  const double half = m.waist_width_ul / 2;
  // The waist cylinder runs laterally with a hip socket at each end.
  dMass mass;
  combine({{cylinder_mass(m.morphology.waist_mass_um, 2, m.morphology.waist_radius_ul, m.waist_width_ul), {}},
           {sphere_mass(c.socket_mass_um, c.socket_radius_ul), {0, half, 0}},
           {sphere_mass(c.socket_mass_um, c.socket_radius_ul), {0, -half, 0}}},
          mass);
  dBodyID body = dBodyCreate(world_.get());
  dBodySetMass(body, &mass);
  dBodySetPosition(body, 0, 0, m.waist_height_ul);
  dMatrix3 lateral;
  dRFromAxisAndAngle(lateral, 1, 0, 0, std::numbers::pi / 2);
  attach_geom(GeomHandle(dCreateCylinder(nullptr, m.morphology.waist_radius_ul, m.waist_width_ul)), body, {}, &lateral);
  attach_geom(GeomHandle(dCreateSphere(nullptr, c.socket_radius_ul)), body, {0, half, 0}, nullptr);
  attach_geom(GeomHandle(dCreateSphere(nullptr, c.socket_radius_ul)), body, {0, -half, 0}, nullptr);
  return body;
}

BipedWorld::Leg BipedWorld::make_leg(Side side, dBodyID waist) {
  const BipedModel& m = *model_;
  const double s = BipedModel::lateral_sign(side);
  const double y = s * m.waist_width_ul / 2;
  const Vec3 hip{0, y, m.waist_height_ul};
  const Vec3 knee{0, y, m.knee_height_ul};
  Leg leg;
  leg.upper = make_upper_leg(hip);
  leg.lower = make_lower_leg(knee, leg.foot_geom);
  join_leg(leg, s, waist, hip, knee);
  set_stops_and_motors(leg);
  return leg;
}

dBodyID BipedWorld::make_upper_leg(const Vec3& hip) {
  // A vertical cylinder from the hip down to the knee socket it carries.
  const BipedModel& m = *model_;
  const ModelConfig& c = m.config;
  const double length = m.limb_length_ul;
  dBodyID upper = nullptr;
  {
    dMass mass;
    const Vec3 com = combine(
        {{cylinder_mass(m.morphology.upper_leg_mass_um, 3, m.morphology.upper_leg_radius_ul, length), {0, 0, -length / 2}},
         {sphere_mass(c.socket_mass_um, c.socket_radius_ul), {0, 0, -length}}},
        mass);
    upper = dBodyCreate(world_.get());
    dBodySetMass(upper, &mass);
    dBodySetPosition(upper, hip.x, hip.y, hip.z + com.z);
    attach_geom(GeomHandle(dCreateCylinder(nullptr, m.morphology.upper_leg_radius_ul, length)), upper,
                {0, 0, -length / 2 - com.z}, nullptr);
    attach_geom(GeomHandle(dCreateSphere(nullptr, c.socket_radius_ul)), upper, {0, 0, -length - com.z}, nullptr);
  }
  return upper;
}

dBodyID BipedWorld::make_lower_leg(const Vec3& knee, dGeomID& foot_geom) {
  // A vertical cylinder from the knee down to the foot, whose axis runs sagittally.
  const BipedModel& m = *model_;
  const ModelConfig& c = m.config;
  const double length = m.limb_length_ul;
  dBodyID lower = nullptr;
  {
    dMass mass;
    const Vec3 com = combine(
        {{cylinder_mass(m.morphology.lower_leg_mass_um, 3, m.morphology.lower_leg_radius_ul, length), {0, 0, -length / 2}},
         {cylinder_mass(c.foot_mass_um, 1, c.foot_radius_ul, c.foot_width_ul), {0, 0, -length}}},
        mass);
    lower = dBodyCreate(world_.get());
    dBodySetMass(lower, &mass);
    dBodySetPosition(lower, knee.x, knee.y, knee.z + com.z);
    attach_geom(GeomHandle(dCreateCylinder(nullptr, m.morphology.lower_leg_radius_ul, length)), lower,
                {0, 0, -length / 2 - com.z}, nullptr);
    dMatrix3 sagittal;
    dRFromAxisAndAngle(sagittal, 0, 1, 0, std::numbers::pi / 2);
    foot_geom = attach_geom(GeomHandle(dCreateCylinder(nullptr, c.foot_radius_ul, c.foot_width_ul)), lower,
                            {0, 0, -length - com.z}, &sagittal);
  }
  return lower;
}

void BipedWorld::join_leg(Leg& leg, double s, dBodyID waist, const Vec3& hip, const Vec3& knee) {
  // Hip: universal joint, axis 1 (on the waist) roll, axis 2 (on the upper leg) pitch. The
  // roll axis is mirrored on the right so that positive roll is abduction on both sides, and
  // the pitch axis points to -y so that positive pitch swings the leg forward (docs/MODEL.md).
  leg.hip = dJointCreateUniversal(world_.get(), nullptr);
  dJointAttach(leg.hip, waist, leg.upper);
  dJointSetUniversalAnchor(leg.hip, hip.x, hip.y, hip.z);
  // Axis 2 first, then 1, then 2 again: avoids ODE's "zero length vector in dRFrom2Axes".
  dJointSetUniversalAxis2(leg.hip, 0, -1, 0);
  dJointSetUniversalAxis1(leg.hip, -s, 0, 0);
  dJointSetUniversalAxis2(leg.hip, 0, -1, 0);
  // Knee: hinge about -y: flexion (the foot swinging back) is negative.
  leg.knee = dJointCreateHinge(world_.get(), nullptr);
  dJointAttach(leg.knee, leg.upper, leg.lower);
  dJointSetHingeAnchor(leg.knee, knee.x, knee.y, knee.z);
  dJointSetHingeAxis(leg.knee, 0, -1, 0);
}

void BipedWorld::set_stops_and_motors(const Leg& leg) {
  // Joint stops at the ranges of Table 1, with restitution; Eq. (1)'s torque ceiling.
  const BipedModel& m = *model_;
  const ModelConfig& c = m.config;
  const JointRange& roll = m.range(LegJoint::kHipRoll);
  const JointRange& pitch = m.range(LegJoint::kHipPitch);
  const JointRange& knee_range = m.range(LegJoint::kKnee);
  dJointSetUniversalParam(leg.hip, dParamLoStop, roll.min_rad);
  dJointSetUniversalParam(leg.hip, dParamHiStop, roll.max_rad);
  dJointSetUniversalParam(leg.hip, dParamLoStop2, pitch.min_rad);
  dJointSetUniversalParam(leg.hip, dParamHiStop2, pitch.max_rad);
  dJointSetUniversalParam(leg.hip, dParamBounce, c.stop_bounce);
  dJointSetUniversalParam(leg.hip, dParamBounce2, c.stop_bounce);
  dJointSetHingeParam(leg.knee, dParamLoStop, knee_range.min_rad);
  dJointSetHingeParam(leg.knee, dParamHiStop, knee_range.max_rad);
  dJointSetHingeParam(leg.knee, dParamBounce, c.stop_bounce);
  dJointSetHingeParam(leg.knee, dParamFudgeFactor, c.stop_fudge_factor);
  dJointSetUniversalParam(leg.hip, dParamFudgeFactor, c.stop_fudge_factor);
  dJointSetUniversalParam(leg.hip, dParamFudgeFactor2, c.stop_fudge_factor);
  dJointSetUniversalParam(leg.hip, dParamFMax, c.torque_max);
  dJointSetUniversalParam(leg.hip, dParamFMax2, c.torque_max);
  dJointSetHingeParam(leg.knee, dParamFMax, c.torque_max);
  if (c.actuator == Actuator::kCompliantMotor) {
    // ODE then solves the motor row as J v_next = v_target - CFM x torque: torque = I (v_target -
    // v_next), implicit, so stable even on the waist's tiny pitch inertia.
    const double cfm = 1.0 / c.actuator_feedback_gain;
    dJointSetUniversalParam(leg.hip, dParamCFM, cfm);
    dJointSetUniversalParam(leg.hip, dParamCFM2, cfm);
    dJointSetHingeParam(leg.knee, dParamCFM, cfm);
  }
}

double BipedWorld::joint_angle(const Leg& leg, LegJoint joint) const {
  switch (joint) {
    case LegJoint::kHipRoll: return dJointGetUniversalAngle1(leg.hip);
    case LegJoint::kHipPitch: return dJointGetUniversalAngle2(leg.hip);
    case LegJoint::kKnee: return dJointGetHingeAngle(leg.knee);
  }
  return 0;
}

double BipedWorld::joint_velocity(const Leg& leg, LegJoint joint) const {
  switch (joint) {
    case LegJoint::kHipRoll: return dJointGetUniversalAngle1Rate(leg.hip);
    case LegJoint::kHipPitch: return dJointGetUniversalAngle2Rate(leg.hip);
    case LegJoint::kKnee: return dJointGetHingeAngleRate(leg.knee);
  }
  return 0;
}

void BipedWorld::command(const JointTargets& targets, const BipedState& now) {
  const double k = model_->config.motor_gain_per_s;
  for (Side side : kSides) {
    const Leg& leg = legs_[static_cast<int>(side)];
    const auto& t = targets[static_cast<int>(side)];
    // Eq. (1): velocity proportional to the angle error; ODE caps the torque at FMax (and, for
    // the compliant motor, makes it I times the velocity error).
    const auto& angle = now.angle_rad[static_cast<int>(side)];
    auto velocity = [&](LegJoint j) { return k * (t[static_cast<int>(j)] - angle[static_cast<int>(j)]); };
    dJointSetUniversalParam(leg.hip, dParamVel, velocity(LegJoint::kHipRoll));
    dJointSetUniversalParam(leg.hip, dParamVel2, velocity(LegJoint::kHipPitch));
    dJointSetHingeParam(leg.knee, dParamVel, velocity(LegJoint::kKnee));
    if (const double c = model_->config.joint_damping; c > 0) {
      const auto& spin = now.velocity_rad_s[static_cast<int>(side)];
      dJointAddUniversalTorques(leg.hip, -c * spin[static_cast<int>(LegJoint::kHipRoll)],
                                -c * spin[static_cast<int>(LegJoint::kHipPitch)]);
      dJointAddHingeTorque(leg.knee, -c * spin[static_cast<int>(LegJoint::kKnee)]);
    }
  }
}

void BipedWorld::step() {
  const ModelConfig& c = model_->config;
  contact_ = {false, false};
  // Every geom collides with the ground; the parts do not collide with each other.
  for (const GeomHandle& geom : geoms_) {
    const int n = dCollide(geom.get(), ground_.get(), c.max_contacts_per_geom, &contact_buffer_[0].geom,
                           sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      dContact& contact = contact_buffer_[static_cast<std::size_t>(i)];
      contact.surface.mode = dContactSoftERP | dContactSoftCFM;
      if (c.friction_model == FrictionModel::kApprox1) contact.surface.mode |= dContactApprox1;
      contact.surface.mu = c.friction_mu * friction_scale_;
      contact.surface.soft_erp = softness_.contact_erp;
      contact.surface.soft_cfm = softness_.contact_cfm;
      if (c.contact_bounce > 0) {
        contact.surface.mode |= dContactBounce;
        contact.surface.bounce = c.contact_bounce;
        contact.surface.bounce_vel = c.contact_bounce_velocity_ul_s;
      }
      dJointID joint = dJointCreateContact(world_.get(), contacts_.get(), &contact);
      dJointAttach(joint, dGeomGetBody(geom.get()), nullptr);
    }
    if (n > 0) {
      for (Side side : kSides) {
        if (geom.get() == legs_[static_cast<int>(side)].foot_geom) contact_[static_cast<int>(side)] = true;
      }
    }
  }
  if (c.solver == Solver::kQuickStep) {
    // QuickStep reorders its constraints with ODE's one global random generator (dRandInt), which
    // every world of the process shares: each world keeps its own generator state and swaps it in
    // under a lock for its step, so that an evaluation is the same whatever else the process runs.
    static std::mutex generator;
    const std::lock_guard lock(generator);
    dRandSetSeed(quickstep_random_);
    dWorldQuickStep(world_.get(), c.time_step_s);
    quickstep_random_ = dRandGetSeed();
  } else {
    dWorldStep(world_.get(), c.time_step_s);
  }
  dJointGroupEmpty(contacts_.get());
}

void BipedWorld::push_waist(const Vec3& force) { dBodyAddForce(waist_, force.x, force.y, force.z); }

Vec3 BipedWorld::waist_force() const {
  const dReal* f = dBodyGetForce(waist_);
  return {f[0], f[1], f[2]};
}

void BipedWorld::twist_waist(const Vec3& torque) { dBodyAddTorque(waist_, torque.x, torque.y, torque.z); }

BodyPoses BipedWorld::body_poses() const {
  BodyPoses poses;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    poses[b].position = to_vec(dBodyGetPosition(bodies_[b]));
    const dReal* q = dBodyGetQuaternion(bodies_[b]);
    poses[b].quaternion = {q[0], q[1], q[2], q[3]};
  }
  return poses;
}

std::vector<GeomShape> BipedWorld::shapes() const {
  std::vector<GeomShape> out;
  for (const GeomHandle& handle : geoms_) {
    dGeomID geom = handle.get();
    GeomShape shape;
    const auto body = std::find(bodies_.begin(), bodies_.end(), dGeomGetBody(geom));
    shape.body = static_cast<int>(body - bodies_.begin());
    if (dGeomGetClass(geom) == dCylinderClass) {
      dReal radius = 0, length = 0;
      dGeomCylinderGetParams(geom, &radius, &length);
      shape.kind = GeomShape::Kind::kCylinder;
      shape.radius = radius;
      shape.length = length;
    } else {
      shape.kind = GeomShape::Kind::kSphere;
      shape.radius = dGeomSphereGetRadius(geom);
    }
    shape.offset.position = to_vec(dGeomGetOffsetPosition(geom));
    dQuaternion q;
    dGeomGetOffsetQuaternion(geom, q);
    shape.offset.quaternion = {q[0], q[1], q[2], q[3]};
    for (int side = 0; side < 2; ++side) {
      if (legs_[static_cast<std::size_t>(side)].foot_geom == geom) {
        shape.foot = true;
        shape.side = side;
      }
    }
    out.push_back(shape);
  }
  return out;
}

namespace {

// The lowest point of a cylinder geom (centre c, unit axis a = its local z, radius r, length l):
// c_z - (l / 2) |a_z| - r sqrt(1 - a_z^2).
double lowest_point_of_cylinder(dGeomID cylinder) {
  dReal radius = 0, length = 0;
  dGeomCylinderGetParams(cylinder, &radius, &length);
  const dReal* r = dGeomGetRotation(cylinder);
  const double axis_z = std::clamp(static_cast<double>(r[10]), -1.0, 1.0);
  return dGeomGetPosition(cylinder)[2] - 0.5 * length * std::abs(axis_z) - radius * std::sqrt(1 - axis_z * axis_z);
}

}  // namespace

BipedState BipedWorld::state() const {
  BipedState s;
  for (Side side : kSides) {
    const int i = static_cast<int>(side);
    const Leg& leg = legs_[i];
    for (LegJoint joint : kLegJoints) {
      s.angle_rad[i][static_cast<int>(joint)] = joint_angle(leg, joint);
      s.velocity_rad_s[i][static_cast<int>(joint)] = joint_velocity(leg, joint);
    }
    s.contact[i] = contact_[i];
    s.foot[i] = to_vec(dGeomGetPosition(leg.foot_geom));
    s.foot_clearance[i] = lowest_point_of_cylinder(leg.foot_geom);
  }
  s.waist = to_vec(dBodyGetPosition(waist_));
  // Heading from the waist's lateral axis (the cylinder may spin about its own axis).
  const dReal* r = dBodyGetRotation(waist_);
  s.heading_rad = std::atan2(-r[1], r[5]);

  // Centre of mass, and the checks that tell a blown-up simulation.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const double mass = body_mass_[b];
    const Vec3 p = to_vec(dBodyGetPosition(bodies_[b]));
    const Vec3 v = to_vec(dBodyGetLinearVel(bodies_[b]));
    s.centre_of_mass.x += mass * p.x;
    s.centre_of_mass.y += mass * p.y;
    s.centre_of_mass.z += mass * p.z;
    const double speed = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const double distance = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (!std::isfinite(speed) || !std::isfinite(distance)) s.finite = false;
    s.max_speed = std::max(s.max_speed, speed);
    s.max_distance = std::max(s.max_distance, distance);
  }
  s.centre_of_mass = {s.centre_of_mass.x / total_mass_, s.centre_of_mass.y / total_mass_,
                      s.centre_of_mass.z / total_mass_};
  return s;
}

}  // namespace bipedevo
