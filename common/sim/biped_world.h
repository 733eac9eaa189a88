// One simulated biped: its own ODE world, bodies, joints, geoms and contact group. Built from
// a BipedModel; every evaluation owns one. Nothing in it is shared between worlds.
#pragma once

#include <array>
#include <vector>

#include <ode/ode.h>

#include "common/sim/biped_model.h"
#include "common/sim/ground.h"
#include "common/sim/ode_handle.h"

namespace bipedevo {

// Per leg, in the body's leg order (the biped: [0] left, [1] right); the first legs() are used.
template <typename T>
using PerLeg = std::array<T, kMaxLegs>;

// Per joint axis of a leg, trunk to foot (BodyPlan::axes; the paper's leg: LegJoint's order); the
// first BipedModel::leg_joints are used.
template <typename T>
using PerAxis = std::array<T, kMaxLegJoints>;

// Desired angles, [leg][axis], radians.
using JointTargets = PerLeg<PerAxis<double>>;

// What the sensors and the evaluation read after a step.
struct BipedState {
  int legs = 2;                                 // how many of the per-leg entries are the body's
  int leg_joints = 3;                           // how many of the per-axis entries are the leg's
  PerLeg<PerAxis<double>> angle_rad{};          // [leg][axis]
  PerLeg<PerAxis<double>> velocity_rad_s{};
  PerLeg<bool> contact{};                       // foot touches the ground, this step
  PerLeg<Vec3> foot{};                          // foot centres
  PerLeg<double> foot_clearance{};              // the foot's lowest point above the ground
  Vec3 waist{};
  Vec3 centre_of_mass{};
  double heading_rad = 0;  // waist's turn about z from its initial heading, (-pi, pi]
  double waist_up_z = 1;   // the cosine of the waist's tilt from its attitude at the start
  bool finite = true;      // every position and velocity is a finite number
  double max_speed = 0;    // fastest body's linear speed
  double max_distance = 0; // farthest body's distance from the origin
};

// Where a body is: its centre of mass and its orientation (quaternion w, x, y, z), world frame.
struct BodyPose {
  Vec3 position{};
  std::array<double, 4> quaternion{1, 0, 0, 0};
};
// In the body plan's order (the biped: waist, left upper, left lower, right upper, right lower).
using BodyPoses = std::vector<BodyPose>;

// One collision shape as ODE has it: a sphere, a capped-less cylinder (axis its local z) or a box,
// fixed to body `body` (index as in BodyPoses) at `offset` from the body's pose.
struct GeomShape {
  enum class Kind { kSphere, kCylinder, kBox };
  Kind kind = Kind::kSphere;
  int body = 0;
  double radius = 0;
  double length = 0;  // cylinders only
  Vec3 sides{};       // boxes only
  BodyPose offset;
  bool foot = false;  // a foot geom (contact with the ground is what the sensors read)
  int side = -1;      // for feet: the leg (the biped: 0 left, 1 right)
};

class BipedWorld {
 public:
  explicit BipedWorld(const BipedModel& model);
  BipedWorld(const BipedWorld&) = delete;
  BipedWorld& operator=(const BipedWorld&) = delete;

  // Sets each joint motor, Eq. (1): target velocity k (theta_d - theta), torque ceiling.
  // `now` is this world's state() since the last step (its angles are theta).
  void command(const JointTargets& targets, const BipedState& now);
  // Collision with the ground (records foot contact), one world step, contacts cleared.
  void step();
  // Positions, angles and contacts as of the last step (contacts false before the first).
  [[nodiscard]] BipedState state() const;
  // The joints' mechanical power over the last step, sum |torque x angular speed| over every joint
  // axis (motors and stops), um ul^2/s^3; only with fitness distance_per_energy (0 otherwise).
  [[nodiscard]] double joint_power() const;
  // Every body's pose, in BodyPoses order (replays; not read by the evaluation).
  [[nodiscard]] BodyPoses body_poses() const;
  // The geoms of the biped, read back from ODE (replays draw exactly what collides).
  [[nodiscard]] std::vector<GeomShape> shapes() const;

  // Pushes the waist with a force / turns it with a torque (world frame) during the next step
  // only: robustness studies and the early-stop tests.
  void push_waist(const Vec3& force);
  // The force pushes have added to the waist for the coming step.
  [[nodiscard]] Vec3 waist_force() const;
  void twist_waist(const Vec3& torque);
  // The ground friction from the next step on: the model's friction_mu x `scale` (1 at the start).
  void set_friction_scale(double scale) { friction_scale_ = scale; }
  [[nodiscard]] double friction_scale() const { return friction_scale_; }

  [[nodiscard]] const BipedModel& model() const { return *model_; }
  [[nodiscard]] const Ground& ground() const { return ground_; }

 private:
  // One joint axis of a leg: a hinge's, or axis 1 or 2 of a universal joint.
  struct Axis {
    dJointID joint = nullptr;
    int universal = 0;         // 0: a hinge; 1 or 2: that axis of a universal joint
    double speed_limit = 0;    // rad/s; 0: none
  };
  struct Leg {
    std::vector<Axis> axes;    // trunk to foot (BodyPlan::axes)
    dGeomID foot_geom = nullptr;
  };
  unsigned long quickstep_random_ = 0;  // this world's state of ODE's generator (--solver quickstep)

  dBodyID make_body(const PlanBody& plan);
  dJointID make_joint(const PlanJoint& plan);
  void pose_at_start(const BodyPlan& plan, const std::vector<dJointID>& joints);
  [[nodiscard]] double lowest_shape() const;
  dGeomID attach_geom(GeomHandle geom, dBodyID body, const Vec3& offset, const dMatrix3* rotation);
  [[nodiscard]] static double joint_angle(const Axis& axis);
  [[nodiscard]] static double joint_velocity(const Axis& axis);
  // Contact joints between `geom` and the ground geom `ground`; true when they touch.
  bool collide(dGeomID geom, dGeomID ground);

  const BipedModel* model_;
  ConstraintSoftness softness_;  // the world's and the contacts' ERP and CFM (constraint_defaults)
  ThreadingHandle threading_;  // outlives the world, which uses it
  WorldHandle world_;
  JointGroupHandle contacts_;
  Ground ground_;
  std::vector<GeomHandle> geoms_;               // every body's shapes, in the plan's order
  std::vector<std::vector<dGeomID>> body_geoms_;  // [body][shape]
  dBodyID waist_ = nullptr;
  std::array<double, 3> waist_up_{};  // the world's up at the start, in the waist's frame
  std::vector<Leg> legs_;
  PerLeg<bool> contact_{};
  std::vector<dBodyID> bodies_;  // BodyPoses order
  std::vector<double> body_mass_;
  double total_mass_ = 0;
  double friction_scale_ = 1.0;
  std::vector<dContact> contact_buffer_;
  std::vector<dJointFeedback> feedback_;  // with fitness distance_per_energy: each joint's forces
};

}  // namespace bipedevo
