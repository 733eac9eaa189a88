// The biped's description (Table 1), built once from the model settings and the genome's
// morphology; read-only while a world simulates it (model apart from state).
//
// Frame: x sagittal (walking direction, the "target" is at +x), y lateral (left is +y), z up;
// the ground is z = 0; at the start the waist is centred above the origin.
#pragma once

#include <array>

#include "common/sim/body_plan.h"
#include "common/sim/genome.h"
#include "common/sim/model_config.h"

namespace bipedevo {

enum class Side { kLeft = 0, kRight = 1 };
// A leg's joints in the networks' output order.
enum class LegJoint { kHipRoll = 0, kHipPitch = 1, kKnee = 2 };

inline constexpr std::array<Side, 2> kSides{Side::kLeft, Side::kRight};
inline constexpr std::array<LegJoint, 3> kLegJoints{LegJoint::kHipRoll, LegJoint::kHipPitch, LegJoint::kKnee};

struct BipedModel {
  ModelConfig config;
  Morphology morphology;
  double limb_length_ul = 0;
  double waist_width_ul = 0;
  // Heights of the waist centre and the knee sockets in the initial upright posture.
  double waist_height_ul = 0;
  double knee_height_ul = 0;
  // Each leg's joint axes (BodyPlan::axes; every leg the same), and their ranges in that order (the
  // paper's leg: indexed by LegJoint).
  int leg_joints = 3;
  std::array<JointRange, kMaxLegJoints> joint_ranges;
  BodyPlan body;  // what the world is built from

  [[nodiscard]] int legs() const { return body.leg_count(); }
  [[nodiscard]] const JointRange& range(int axis) const { return joint_ranges[static_cast<std::size_t>(axis)]; }
  [[nodiscard]] const JointRange& range(LegJoint joint) const { return range(static_cast<int>(joint)); }
  // The angles a command in [-1, 1] maps to: the axis's range, the paper's knee's reaching
  // knee_command_overshoot_rad past its straight stop.
  [[nodiscard]] JointRange command_range(int axis) const;
  [[nodiscard]] JointRange command_range(LegJoint joint) const { return command_range(static_cast<int>(joint)); }
  // +1 for the left leg, -1 for the right (its lateral offset sign).
  [[nodiscard]] static double lateral_sign(Side side) { return side == Side::kLeft ? 1.0 : -1.0; }
  // The same for leg `leg` of the body (pair by pair, left then right).
  [[nodiscard]] double lateral_sign(int leg) const { return body.legs[static_cast<std::size_t>(leg)].side == 0 ? 1.0 : -1.0; }

  // The paper's biped of Table 1 with the genome's morphology.
  static BipedModel build(const ModelConfig& config, const Morphology& morphology);
  // A body given as data (a URDF file): its joint ranges (the same on every leg) and its knee
  // height (the first leg's) come from it; the morphology genes are not used. Throws std::invalid_argument.
  static BipedModel from_plan(const ModelConfig& config, BodyPlan body);
};

}  // namespace bipedevo
