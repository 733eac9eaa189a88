// One list of ModelConfig's fields, visited by the JSON codec and the command-line flags, so a
// new parameter is added in one place.
#pragma once

#include "common/sim/model_config.h"

namespace bipedevo {

// Calls visit(name, field, help) for every field of `config` (const or not).
template <typename Config, typename Visitor>
void visit_model_fields(Config& config, Visitor&& visit) {
  visit("limb_reading", config.limb_reading, "legs/waist length: socket_radii (1.6 ul) or table1 (8 ul)");
  visit("socket_radius_ul", config.socket_radius_ul, "hip/knee socket radius");
  visit("socket_mass_um", config.socket_mass_um, "hip/knee socket mass");
  visit("foot_radius_ul", config.foot_radius_ul, "foot cylinder radius");
  visit("foot_width_ul", config.foot_width_ul, "foot cylinder length (along the walking direction)");
  visit("foot_mass_um", config.foot_mass_um, "foot mass");
  visit("limb_radius_min_ul", config.limb_radius_min_ul, "evolved limb/waist radius, lower bound");
  visit("limb_radius_max_ul", config.limb_radius_max_ul, "evolved limb/waist radius, upper bound");
  visit("limb_mass_min_um", config.limb_mass_min_um, "evolved limb/waist mass, lower bound");
  visit("limb_mass_max_um", config.limb_mass_max_um, "evolved limb/waist mass, upper bound");
  visit("knee_min_rad", config.knee_min_rad, "knee stop, flexed");
  visit("knee_max_rad", config.knee_max_rad, "knee stop, straight");
  visit("hip_pitch_min_rad", config.hip_pitch_min_rad, "hip pitch stop, backward");
  visit("hip_pitch_max_rad", config.hip_pitch_max_rad, "hip pitch stop, forward");
  visit("hip_roll_min_rad", config.hip_roll_min_rad, "hip roll stop, adduction");
  visit("hip_roll_max_rad", config.hip_roll_max_rad, "hip roll stop, abduction");
  visit("stop_bounce", config.stop_bounce, "restitution at the joint stops");
  visit("stop_fudge_factor", config.stop_fudge_factor, "ODE fudge factor of a motor on a stop");
  visit("motor_gain_per_s", config.motor_gain_per_s, "Eq. (1) gain k: target velocity k (theta_d - theta)");
  visit("torque_max", config.torque_max, "Eq. (1) torque ceiling, um ul^2/s^2");
  visit("actuator", config.actuator, "Eq. (1) as velocity_motor (ODE motor) or compliant_motor (finite gain I)");
  visit("actuator_feedback_gain", config.actuator_feedback_gain, "Eq. (1) feedback gain I of compliant_motor, um ul^2/s");
  visit("gravity_ul_per_s2", config.gravity_ul_per_s2, "gravity");
  visit("time_step_s", config.time_step_s, "simulation time step");
  visit("solver", config.solver, "ODE stepper: step or quickstep");
  visit("quickstep_iterations", config.quickstep_iterations, "iterations of quickstep");
  visit("world_erp", config.world_erp, "world error reduction parameter");
  visit("world_cfm", config.world_cfm, "world constraint force mixing");
  visit("friction_mu", config.friction_mu, "Coulomb friction coefficient (dContactApprox1)");
  visit("contact_soft_erp", config.contact_soft_erp, "contact ERP");
  visit("contact_soft_cfm", config.contact_soft_cfm, "contact CFM");
  visit("contact_surface_layer_ul", config.contact_surface_layer_ul, "contact surface layer");
  visit("max_contacts_per_geom", config.max_contacts_per_geom, "contact points per geom and step");
  visit("initial_command_steps", config.initial_command_steps, "steps driven by the initial commands");
  visit("weight_scale", config.weight_scale, "network weight = gene x this");
  visit("global_position_gain", config.global_position_gain,
        "global sensing: waist and foot sagittal positions enter the networks times this");
  visit("heading_input", config.heading_input,
        "global sensing's orientation input: magnitude (|heading|, both legs) or mirrored (towards own side)");
  visit("global_position_frame", config.global_position_frame,
        "global sensing's positions from the start (world) or the body (waist from the feet, foot from the waist)");
  visit("twist_limit_rad", config.twist_limit_rad, "heading change that ends an evaluation (twisted)");
  visit("airborne_steps_limit", config.airborne_steps_limit, "consecutive both-feet-off steps that end it (running)");
  visit("fall_height_fraction", config.fall_height_fraction, "fell: waist below this x initial knee height");
  visit("distance", config.distance, "fitness point: com (whole body) or waist");
  visit("unstable_distance_ul", config.unstable_distance_ul, "a body this far away: unstable");
  visit("unstable_speed_ul_per_s", config.unstable_speed_ul_per_s, "a body this fast: unstable");
  visit("evaluation_noise_force", config.evaluation_noise_force,
        "beyond the paper: random waist force per step, each component up to this, um ul/s^2 (0: none)");
  visit("evaluation_noise_trials", config.evaluation_noise_trials, "noisy walks averaged into the fitness");
}

}  // namespace bipedevo
