#include "common/sim/biped_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <stdexcept>

#include <urdf_model/pose.h>

namespace bipedevo {
namespace {

Vec3 to_vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// The lowest point of a geom. A cylinder (centre c, unit axis a = its local z, radius r, length l):
// c_z - (l / 2) |a_z| - r sqrt(1 - a_z^2); a box: c_z minus its half sides times how far each of
// its axes points down; a sphere: c_z - r.
double lowest_point(dGeomID geom) {
  const dReal* r = dGeomGetRotation(geom);
  const double z = dGeomGetPosition(geom)[2];
  switch (dGeomGetClass(geom)) {
    case dCylinderClass: {
      dReal radius = 0, length = 0;
      dGeomCylinderGetParams(geom, &radius, &length);
      const double axis_z = std::clamp(static_cast<double>(r[10]), -1.0, 1.0);
      return z - 0.5 * length * std::abs(axis_z) - radius * std::sqrt(1 - axis_z * axis_z);
    }
    case dBoxClass: {
      dVector3 sides;
      dGeomBoxGetLengths(geom, sides);
      return z - 0.5 * (sides[0] * std::abs(r[8]) + sides[1] * std::abs(r[9]) + sides[2] * std::abs(r[10]));
    }
    default: return z - dGeomSphereGetRadius(geom);
  }
}

}  // namespace

BipedWorld::BipedWorld(const BipedModel& model)
    : model_(&model), softness_(constraint_softness(model.config)), ground_(model.config) {
  ensure_ode_ready_for_this_thread();
  const ModelConfig& c = model.config;
  threading_.reset(dThreadingAllocateSelfThreadedImplementation());
  world_.reset(dWorldCreate());
  dWorldSetStepThreadingImplementation(world_.get(), dThreadingImplementationGetFunctions(threading_.get()),
                                       threading_.get());
  contacts_.reset(dJointGroupCreate(0));
  const Vec3 gravity = ground_.gravity(c.gravity_ul_per_s2);
  dWorldSetGravity(world_.get(), gravity.x, gravity.y, gravity.z);
  dWorldSetERP(world_.get(), softness_.world_erp);
  dWorldSetCFM(world_.get(), softness_.world_cfm);
  dWorldSetContactSurfaceLayer(world_.get(), c.contact_surface_layer_ul);
  dWorldSetQuickStepNumIterations(world_.get(), c.quickstep_iterations);
  if (c.linear_damping > 0) dWorldSetLinearDamping(world_.get(), c.linear_damping);
  if (c.angular_damping > 0) dWorldSetAngularDamping(world_.get(), c.angular_damping);
  // Bodies never sleep: a standing biped must stay simulated.
  dWorldSetAutoDisableFlag(world_.get(), 0);

  const BodyPlan& plan = model.body;
  for (const PlanBody& body : plan.bodies) bodies_.push_back(make_body(body));
  std::vector<dJointID> joints;
  for (const PlanJoint& joint : plan.joints) joints.push_back(make_joint(joint));
  pose_at_start(plan, joints);
  waist_ = bodies_[0];
  // The waist's up at the start, in its own frame: the third row of its rotation.
  const dReal* start = dBodyGetRotation(waist_);
  waist_up_ = {start[8], start[9], start[10]};
  for (int k = 0; k < plan.leg_count(); ++k) {
    const PlanLeg& leg = plan.legs[static_cast<std::size_t>(k)];
    Leg& made = legs_.emplace_back();
    for (const LegAxis& a : plan.axes(k)) {
      const bool universal = plan.joints[static_cast<std::size_t>(a.joint)].kind == PlanJoint::Kind::kUniversal;
      made.axes.push_back({.joint = joints[static_cast<std::size_t>(a.joint)], .universal = universal ? a.axis : 0,
                           .speed_limit = plan.speed(a)});
    }
    made.foot_geom = body_geoms_[static_cast<std::size_t>(leg.lower)][static_cast<std::size_t>(leg.foot_shape)];
  }
  contact_buffer_.resize(static_cast<std::size_t>(c.max_contacts_per_geom));
  if (c.fitness == FitnessMeasure::kDistancePerEnergy) {
    // The joints report their forces (joint_power); this changes nothing of the motion.
    feedback_.resize(plan.joints.size());
    std::size_t next = 0;
    for (const Leg& leg : legs_) {
      for (const Axis& axis : leg.axes) {
        if (axis.universal != 2) dJointSetFeedback(axis.joint, &feedback_[next++]);
      }
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    dMass mass;
    dBodyGetMass(bodies_[b], &mass);
    body_mass_.push_back(mass.mass);
    total_mass_ += mass.mass;
  }
}

// The joints are made in the pose where every angle reads 0 (ODE measures a joint's angles from
// the bodies' attitudes when its axes are set). A body whose joints start elsewhere (PlanJoint's
// start angles; none of the paper's biped's) is then turned there: from the trunk out, each
// joint's child and every body below it about the joint's axis through its anchor, after which the
// whole body is raised or lowered so that its lowest shape is as high as in the zero pose.
void BipedWorld::pose_at_start(const BodyPlan& plan, const std::vector<dJointID>& joints) {
  if (std::all_of(plan.joints.begin(), plan.joints.end(), [](const PlanJoint& j) { return j.start1 == 0 && j.start2 == 0; })) {
    return;
  }
  const double lowest = lowest_shape();
  for (std::size_t k = 0; k < plan.joints.size(); ++k) {
    const PlanJoint& joint = plan.joints[k];
    // The joint's child and the bodies below it (the plan lists a joint before the joints below it).
    std::vector<bool> below(bodies_.size(), false);
    below[static_cast<std::size_t>(joint.child)] = true;
    for (std::size_t n = k + 1; n < plan.joints.size(); ++n) {
      if (below[static_cast<std::size_t>(plan.joints[n].parent)]) below[static_cast<std::size_t>(plan.joints[n].child)] = true;
    }
    for (int axis = 1; axis <= 2; ++axis) {
      const double angle = axis == 1 ? joint.start1 : joint.start2;
      if (angle == 0) continue;
      dVector3 anchor, direction;
      if (joint.kind == PlanJoint::Kind::kUniversal) {
        dJointGetUniversalAnchor(joints[k], anchor);
        (axis == 1 ? dJointGetUniversalAxis1 : dJointGetUniversalAxis2)(joints[k], direction);
      } else {
        dJointGetHingeAnchor(joints[k], anchor);
        dJointGetHingeAxis(joints[k], direction);
      }
      // ODE reads a child turned right-handed by a about the axis as the angle -a.
      dMatrix3 turn;
      dRFromAxisAndAngle(turn, direction[0], direction[1], direction[2], -angle);
      for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (!below[b]) continue;
        const dReal* p = dBodyGetPosition(bodies_[b]);
        const dVector3 from{p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2]};
        dVector3 to;
        dMultiply0_331(to, turn, from);
        dBodySetPosition(bodies_[b], anchor[0] + to[0], anchor[1] + to[1], anchor[2] + to[2]);
        dMatrix3 attitude;
        dMultiply0_333(attitude, turn, dBodyGetRotation(bodies_[b]));
        dBodySetRotation(bodies_[b], attitude);
      }
    }
  }
  const double rise = lowest - lowest_shape();
  for (dBodyID body : bodies_) {
    const dReal* p = dBodyGetPosition(body);
    dBodySetPosition(body, p[0], p[1], p[2] + rise);
  }
}

double BipedWorld::lowest_shape() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const GeomHandle& geom : geoms_) lowest = std::min(lowest, lowest_point(geom.get()));
  return lowest;
}

dGeomID BipedWorld::attach_geom(GeomHandle geom, dBodyID body, const Vec3& offset, const dMatrix3* rotation) {
  dGeomSetBody(geom.get(), body);
  dGeomSetOffsetPosition(geom.get(), offset.x, offset.y, offset.z);
  if (rotation != nullptr) dGeomSetOffsetRotation(geom.get(), *rotation);
  geoms_.push_back(std::move(geom));
  return geoms_.back().get();
}

dBodyID BipedWorld::make_body(const PlanBody& plan) {
  const std::array<double, 6>& i = plan.mass.inertia;
  dMass mass;
  dMassSetParameters(&mass, plan.mass.mass, 0, 0, 0, i[0], i[1], i[2], i[3], i[4], i[5]);
  dBodyID body = dBodyCreate(world_.get());
  dBodySetMass(body, &mass);
  const Vec3 position = plan.position();
  dBodySetPosition(body, position.x, position.y, position.z);
  std::vector<dGeomID>& geoms = body_geoms_.emplace_back();
  for (const PlanShape& shape : plan.shapes) {
    GeomHandle geom;
    switch (shape.kind) {
      case PlanShape::Kind::kSphere: geom.reset(dCreateSphere(nullptr, shape.radius)); break;
      case PlanShape::Kind::kCylinder: geom.reset(dCreateCylinder(nullptr, shape.radius, shape.length)); break;
      case PlanShape::Kind::kBox: geom.reset(dCreateBox(nullptr, shape.sides.x, shape.sides.y, shape.sides.z)); break;
    }
    dMatrix3 rotation;
    if (shape.rpy) {
      // URDF's own conversion (urdfdom's), then ODE's.
      urdf::Rotation r;
      r.setFromRPY(shape.rpy->x, shape.rpy->y, shape.rpy->z);
      const dQuaternion q{r.w, r.x, r.y, r.z};
      dRfromQ(rotation, q);
    }
    geoms.push_back(attach_geom(std::move(geom), body, plan.offset(shape), shape.rpy ? &rotation : nullptr));
  }
  return body;
}

dJointID BipedWorld::make_joint(const PlanJoint& plan) {
  // Joint stops with restitution; Eq. (1)'s torque ceiling. With the compliant motor ODE solves
  // the motor row as J v_next = v_target - CFM x torque: torque = I (v_target - v_next),
  // implicit, so stable even on the waist's tiny pitch inertia.
  const ModelConfig& c = model_->config;
  const double torque = model_->body.torque_max;
  const bool compliant = c.actuator == Actuator::kCompliantMotor;
  const double cfm = 1.0 / c.actuator_feedback_gain;
  dBodyID parent = bodies_[static_cast<std::size_t>(plan.parent)];
  dBodyID child = bodies_[static_cast<std::size_t>(plan.child)];
  const Vec3 anchor = model_->body.body(plan.child).frame;
  dJointID joint = nullptr;
  if (plan.kind == PlanJoint::Kind::kUniversal) {
    joint = dJointCreateUniversal(world_.get(), nullptr);
    dJointAttach(joint, parent, child);
    dJointSetUniversalAnchor(joint, anchor.x, anchor.y, anchor.z);
    // Axis 2 first, then 1, then 2 again: avoids ODE's "zero length vector in dRFrom2Axes".
    dJointSetUniversalAxis2(joint, plan.axis2.x, plan.axis2.y, plan.axis2.z);
    dJointSetUniversalAxis1(joint, plan.axis1.x, plan.axis1.y, plan.axis1.z);
    dJointSetUniversalAxis2(joint, plan.axis2.x, plan.axis2.y, plan.axis2.z);
    if (!plan.continuous1) {
      dJointSetUniversalParam(joint, dParamLoStop, plan.range1.min_rad);
      dJointSetUniversalParam(joint, dParamHiStop, plan.range1.max_rad);
    }
    if (!plan.continuous2) {
      dJointSetUniversalParam(joint, dParamLoStop2, plan.range2.min_rad);
      dJointSetUniversalParam(joint, dParamHiStop2, plan.range2.max_rad);
    }
    dJointSetUniversalParam(joint, dParamBounce, c.stop_bounce);
    dJointSetUniversalParam(joint, dParamBounce2, c.stop_bounce);
    dJointSetUniversalParam(joint, dParamFudgeFactor, c.stop_fudge_factor);
    dJointSetUniversalParam(joint, dParamFudgeFactor2, c.stop_fudge_factor);
    dJointSetUniversalParam(joint, dParamFMax, plan.torque(1, torque));
    dJointSetUniversalParam(joint, dParamFMax2, plan.torque(2, torque));
    if (compliant) {
      dJointSetUniversalParam(joint, dParamCFM, cfm);
      dJointSetUniversalParam(joint, dParamCFM2, cfm);
    }
  } else {
    joint = dJointCreateHinge(world_.get(), nullptr);
    dJointAttach(joint, parent, child);
    dJointSetHingeAnchor(joint, anchor.x, anchor.y, anchor.z);
    dJointSetHingeAxis(joint, plan.axis1.x, plan.axis1.y, plan.axis1.z);
    if (!plan.continuous1) {
      dJointSetHingeParam(joint, dParamLoStop, plan.range1.min_rad);
      dJointSetHingeParam(joint, dParamHiStop, plan.range1.max_rad);
    }
    dJointSetHingeParam(joint, dParamBounce, c.stop_bounce);
    dJointSetHingeParam(joint, dParamFudgeFactor, c.stop_fudge_factor);
    dJointSetHingeParam(joint, dParamFMax, plan.torque(1, torque));
    if (compliant) dJointSetHingeParam(joint, dParamCFM, cfm);
  }
  return joint;
}

double BipedWorld::joint_angle(const Axis& axis) {
  switch (axis.universal) {
    case 1: return dJointGetUniversalAngle1(axis.joint);
    case 2: return dJointGetUniversalAngle2(axis.joint);
    default: return dJointGetHingeAngle(axis.joint);
  }
}

double BipedWorld::joint_velocity(const Axis& axis) {
  switch (axis.universal) {
    case 1: return dJointGetUniversalAngle1Rate(axis.joint);
    case 2: return dJointGetUniversalAngle2Rate(axis.joint);
    default: return dJointGetHingeAngleRate(axis.joint);
  }
}

namespace {

// The torque a joint's motor and stops put on its first body about `axis`, from the joint's
// feedback: the feedback's torque on that body less the moment of its force about the anchor.
double axis_torque(dJointID joint, const dVector3& anchor, const dVector3& axis) {
  const dJointFeedback* f = dJointGetFeedback(joint);
  const dReal* p = dBodyGetPosition(dJointGetBody(joint, 0));
  const double r[3] = {anchor[0] - p[0], anchor[1] - p[1], anchor[2] - p[2]};
  const double m[3] = {f->t1[0] - (r[1] * f->f1[2] - r[2] * f->f1[1]), f->t1[1] - (r[2] * f->f1[0] - r[0] * f->f1[2]),
                       f->t1[2] - (r[0] * f->f1[1] - r[1] * f->f1[0])};
  return m[0] * axis[0] + m[1] * axis[1] + m[2] * axis[2];
}

// |torque x relative angular speed| of a hinge over the last step.
double hinge_power(dJointID hinge) {
  dVector3 anchor, axis;
  dJointGetHingeAnchor(hinge, anchor);
  dJointGetHingeAxis(hinge, axis);
  return std::abs(axis_torque(hinge, anchor, axis) * dJointGetHingeAngleRate(hinge));
}

// |torque x relative angular speed| of one axis over the last step.
double axis_power(dJointID joint, int universal) {
  if (universal == 0) return hinge_power(joint);
  dVector3 anchor, axis;
  dJointGetUniversalAnchor(joint, anchor);
  (universal == 1 ? dJointGetUniversalAxis1 : dJointGetUniversalAxis2)(joint, axis);
  return std::abs(axis_torque(joint, anchor, axis) *
                  (universal == 1 ? dJointGetUniversalAngle1Rate : dJointGetUniversalAngle2Rate)(joint));
}

}  // namespace

double BipedWorld::joint_power() const {
  if (feedback_.empty()) return 0;
  double power = 0;
  for (const Leg& leg : legs_) {
    // A leg's first two axes (the paper's hip) are summed before they are added.
    const std::size_t n = leg.axes.size();
    if (n >= 2) {
      power += axis_power(leg.axes[0].joint, leg.axes[0].universal) + axis_power(leg.axes[1].joint, leg.axes[1].universal);
    }
    for (std::size_t a = n >= 2 ? 2 : 0; a < n; ++a) power += axis_power(leg.axes[a].joint, leg.axes[a].universal);
  }
  return power;
}

void BipedWorld::command(const JointTargets& targets, const BipedState& now) {
  const double k = model_->config.motor_gain_per_s;
  const double damping = model_->config.joint_damping;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    const auto& t = targets[i];
    // Eq. (1): velocity proportional to the angle error; ODE caps the torque at FMax (and, for
    // the compliant motor, makes it I times the velocity error).
    const auto& angle = now.angle_rad[i];
    for (std::size_t a = 0; a < leg.axes.size(); ++a) {
      const Axis& axis = leg.axes[a];
      double v = k * (t[a] - angle[a]);
      // A body's joint with a speed limit (URDF velocity) caps the target velocity at it.
      if (axis.speed_limit > 0) v = std::clamp(v, -axis.speed_limit, axis.speed_limit);
      if (axis.universal == 0) {
        dJointSetHingeParam(axis.joint, dParamVel, v);
      } else {
        dJointSetUniversalParam(axis.joint, axis.universal == 1 ? dParamVel : dParamVel2, v);
      }
    }
    if (damping > 0) {
      const auto& spin = now.velocity_rad_s[i];
      for (std::size_t a = 0; a < leg.axes.size(); ++a) {
        const Axis& axis = leg.axes[a];
        if (axis.universal == 0) {
          dJointAddHingeTorque(axis.joint, -damping * spin[a]);
        } else if (axis.universal == 1) {
          // A universal joint's two axes in one call (axis 2 follows axis 1).
          dJointAddUniversalTorques(axis.joint, -damping * spin[a], -damping * spin[a + 1]);
        }
      }
    }
  }
}

void BipedWorld::step() {
  const ModelConfig& c = model_->config;
  contact_ = {};
  // Every geom collides with the ground near it (ground.h); the parts do not collide with each
  // other. A foot touching any of it is in contact.
  for (const GeomHandle& geom : geoms_) {
    bool touches = false;
    ground_.near(geom.get(), [&](dGeomID ground) { touches = collide(geom.get(), ground) || touches; });
    if (touches) {
      for (std::size_t i = 0; i < legs_.size(); ++i) {
        if (geom.get() == legs_[i].foot_geom) contact_[i] = true;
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

bool BipedWorld::collide(dGeomID geom, dGeomID ground) {
  const ModelConfig& c = model_->config;
  const int n = dCollide(geom, ground, c.max_contacts_per_geom, &contact_buffer_[0].geom, sizeof(dContact));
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
    dJointAttach(joint, dGeomGetBody(geom), nullptr);
  }
  return n > 0;
}

void BipedWorld::push_waist(const Vec3& force) { dBodyAddForce(waist_, force.x, force.y, force.z); }

Vec3 BipedWorld::waist_force() const {
  const dReal* f = dBodyGetForce(waist_);
  return {f[0], f[1], f[2]};
}

void BipedWorld::twist_waist(const Vec3& torque) { dBodyAddTorque(waist_, torque.x, torque.y, torque.z); }

BodyPoses BipedWorld::body_poses() const {
  BodyPoses poses(bodies_.size());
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
    } else if (dGeomGetClass(geom) == dBoxClass) {
      dVector3 sides;
      dGeomBoxGetLengths(geom, sides);
      shape.kind = GeomShape::Kind::kBox;
      shape.sides = to_vec(sides);
    } else {
      shape.kind = GeomShape::Kind::kSphere;
      shape.radius = dGeomSphereGetRadius(geom);
    }
    shape.offset.position = to_vec(dGeomGetOffsetPosition(geom));
    dQuaternion q;
    dGeomGetOffsetQuaternion(geom, q);
    shape.offset.quaternion = {q[0], q[1], q[2], q[3]};
    for (std::size_t side = 0; side < legs_.size(); ++side) {
      if (legs_[side].foot_geom == geom) {
        shape.foot = true;
        shape.side = static_cast<int>(side);
      }
    }
    out.push_back(shape);
  }
  return out;
}

BipedState BipedWorld::state() const {
  BipedState s;
  s.legs = static_cast<int>(legs_.size());
  s.leg_joints = model_->leg_joints;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    for (std::size_t a = 0; a < leg.axes.size(); ++a) {
      s.angle_rad[i][a] = joint_angle(leg.axes[a]);
      s.velocity_rad_s[i][a] = joint_velocity(leg.axes[a]);
    }
    s.contact[i] = contact_[i];
    s.foot[i] = to_vec(dGeomGetPosition(leg.foot_geom));
    s.foot_clearance[i] = lowest_point(leg.foot_geom) - ground_.height(s.foot[i].x, s.foot[i].y);
  }
  s.waist = to_vec(dBodyGetPosition(waist_));
  // Heading from the waist's lateral axis (the cylinder may spin about its own axis).
  const dReal* r = dBodyGetRotation(waist_);
  s.heading_rad = std::atan2(-r[1], r[5]);
  s.waist_up_z = r[8] * waist_up_[0] + r[9] * waist_up_[1] + r[10] * waist_up_[2];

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
