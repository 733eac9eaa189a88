#include "common/sim/biped_model.h"

#include <algorithm>

namespace bipedevo {

double JointRange::from_unit(double unit) const { return min_rad + (unit + 1.0) * 0.5 * (max_rad - min_rad); }

double JointRange::to_unit(double angle) const {
  return std::clamp(2.0 * (angle - min_rad) / (max_rad - min_rad) - 1.0, -1.0, 1.0);
}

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
  return model;
}

}  // namespace bipedevo
