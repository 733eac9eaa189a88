// One list of ModelConfig's fields, visited by the JSON codec and the command-line flags, so a
// new parameter is added in one place.
#pragma once

#include <numbers>

#include "common/sim/model_config.h"
#include "common/util/fields.h"

namespace bipedevo {

// The parts of ModelConfig (model_config.h), as the flags group them.
enum class ModelPart { kBodyAndWorld, kTask, kProtocol, kRound, kPolicy };

// BodyAndWorld, first third: the body, the joints and the actuators (Table 1, Eq. 1).
template <typename Config, typename Field>
void visit_body_fields(Config& config, Field&& body) {
  constexpr double kPi = std::numbers::pi;
  body("limb_reading", config.limb_reading, "legs/waist length: socket_radii (1.6 ul) or table1 (8 ul)", Unbounded{});
  body("socket_radius_ul", config.socket_radius_ul, "hip/knee socket radius", Range{1e-3, 10.0});
  body("socket_mass_um", config.socket_mass_um, "hip/knee socket mass", Range{1e-3, 1e3});
  body("foot_radius_ul", config.foot_radius_ul, "foot cylinder radius", Range{1e-3, 10.0});
  body("foot_width_ul", config.foot_width_ul, "foot cylinder length (along the walking direction)", Range{1e-3, 10.0});
  body("foot_mass_um", config.foot_mass_um, "foot mass", Range{1e-3, 1e3});
  body("limb_radius_min_ul", config.limb_radius_min_ul, "evolved limb/waist radius, lower bound", Range{1e-3, 10.0});
  body("limb_radius_max_ul", config.limb_radius_max_ul, "evolved limb/waist radius, upper bound", Range{1e-3, 10.0});
  body("limb_mass_min_um", config.limb_mass_min_um, "evolved limb/waist mass, lower bound", Range{1e-3, 1e3});
  body("limb_mass_max_um", config.limb_mass_max_um, "evolved limb/waist mass, upper bound", Range{1e-3, 1e3});
  body("knee_min_rad", config.knee_min_rad, "knee stop, flexed", Range{-kPi, kPi});
  body("knee_max_rad", config.knee_max_rad, "knee stop, straight", Range{-kPi, kPi});
  body("knee_command_overshoot_rad", config.knee_command_overshoot_rad,
        "beyond the paper: the knee's commanded range reaches this far past its straight stop (0: the joint's range)",
        Range{0.0, kPi});
  body("hip_pitch_min_rad", config.hip_pitch_min_rad, "hip pitch stop, backward", Range{-kPi / 2, kPi / 2});
  body("hip_pitch_max_rad", config.hip_pitch_max_rad, "hip pitch stop, forward", Range{-kPi / 2, kPi / 2});
  body("hip_roll_min_rad", config.hip_roll_min_rad, "hip roll stop, adduction", Range{-kPi / 2, kPi / 2});
  body("hip_roll_max_rad", config.hip_roll_max_rad, "hip roll stop, abduction", Range{-kPi / 2, kPi / 2});
  body("stop_bounce", config.stop_bounce, "restitution at the joint stops", Range{0.0, 1.0});
  body("stop_fudge_factor", config.stop_fudge_factor, "ODE fudge factor of a motor on a stop", Range{0.0, 1.0});
  body("motor_gain_per_s", config.motor_gain_per_s, "Eq. (1) gain k: target velocity k (theta_d - theta)", Range{0.0, 1e4});
  body("torque_max", config.torque_max, "Eq. (1) torque ceiling, um ul^2/s^2", Range{0.0, 1e7});
  body("actuator", config.actuator, "Eq. (1) as velocity_motor (ODE motor) or compliant_motor (finite gain I)", Unbounded{});
  body("actuator_feedback_gain", config.actuator_feedback_gain, "Eq. (1) feedback gain I of compliant_motor, um ul^2/s", Range{1e-3, 1e9});
}

// BodyAndWorld, second third: the world and the ground contacts (the simulator).
template <typename Config, typename Field>
void visit_world_fields(Config& config, Field&& body) {
  body("gravity_ul_per_s2", config.gravity_ul_per_s2, "gravity", Range{0.0, 1e3});
  body("time_step_s", config.time_step_s, "simulation time step", Range{1e-5, 0.1});
  body("solver", config.solver, "ODE stepper: step or quickstep", Unbounded{});
  body("quickstep_iterations", config.quickstep_iterations, "iterations of quickstep", Range{1, 1000});
  body("world_erp", config.world_erp, "world error reduction parameter", Range{0.0, 1.0});
  body("world_cfm", config.world_cfm, "world constraint force mixing", Range{0.0, 1.0});
  body("constraint_defaults", config.constraint_defaults,
        "constraint softness: ode (world_/contact_ erp and cfm as set) or mathengine (the paper's simulator's "
        "defaults, epsilon 0.01 x time step and gamma 0.2 on every row)", Unbounded{});
  body("friction_mu", config.friction_mu, "friction: coefficient (approx1) or force bound (pyramid)", Range{0.0, 1e4});
  body("friction_model", config.friction_model, "ground friction: approx1 (Coulomb, mu x load) or pyramid (bound mu)",
        Unbounded{});
  body("linear_damping", config.linear_damping, "beyond the paper: ODE world linear velocity damping per step", Range{0.0, 1.0});
  body("angular_damping", config.angular_damping, "beyond the paper: ODE world angular velocity damping per step",
        Range{0.0, 1.0});
  body("joint_damping", config.joint_damping, "beyond the paper: viscous joint torque per rad/s, um ul^2/s",
        Range{0.0, 1e4});
  body("contact_soft_erp", config.contact_soft_erp, "contact ERP", Range{0.0, 1.0});
  body("contact_soft_cfm", config.contact_soft_cfm, "contact CFM", Range{0.0, 1.0});
  body("contact_bounce", config.contact_bounce, "beyond the paper: ground contact restitution (0 none, 1 elastic)",
        Range{0.0, 1.0});
  body("contact_bounce_velocity_ul_s", config.contact_bounce_velocity_ul_s,
        "beyond the paper: slowest approach that bounces, with contact_bounce", Range{0.0, 100.0});
  body("contact_surface_layer_ul", config.contact_surface_layer_ul, "contact surface layer", Range{0.0, 1.0});
  body("max_contacts_per_geom", config.max_contacts_per_geom, "contact points per geom and step", Range{1, 16});
}

// BodyAndWorld, last third: the controller's wiring, the early stops and the fitness.
template <typename Config, typename Field>
void visit_controller_fields(Config& config, Field&& body) {
  constexpr double kPi = std::numbers::pi;
  body("initial_command_steps", config.initial_command_steps, "steps driven by the initial commands", Range{0, 100000});
  body("weight_scale", config.weight_scale, "network weight = gene x this", Range{0.0, 1e3});
  body("global_position_gain", config.global_position_gain,
        "global sensing: waist and foot sagittal positions enter the networks times this", Range{0.0, 1e3});
  body("heading_input", config.heading_input,
        "global sensing's orientation input: magnitude (|heading|, both legs) or mirrored (towards own side)", Unbounded{});
  body("global_position_frame", config.global_position_frame,
        "global sensing's positions from the start (world) or the body (waist from the feet, foot from the waist)", Unbounded{});
  body("twist_limit_rad", config.twist_limit_rad, "heading change that ends an evaluation (twisted)", Range{0.0, kPi});
  body("airborne_steps_limit", config.airborne_steps_limit, "consecutive both-feet-off steps that end it (running)", Range{1, 100000});
  body("fall_height_fraction", config.fall_height_fraction, "fell: waist below this x initial knee height", Range{0.0, 2.0});
  body("distance", config.distance, "fitness point: com (whole body) or waist", Unbounded{});
  body("unstable_distance_ul", config.unstable_distance_ul, "a body this far away: unstable", Range{1.0, 1e9});
  body("unstable_speed_ul_per_s", config.unstable_speed_ul_per_s, "a body this fast: unstable", Range{1.0, 1e9});
}

// The task: the fitness, the early stops and the terrain (docs/MODEL.md, "The task").
template <typename Config, typename Field>
void visit_task_fields(Config& config, Field&& task) {
  task("fitness", config.fitness,
       "beyond the paper: the fitness, distance (sagittal, the paper's), speed (distance / time walked) or "
       "distance_per_energy (distance / the joints' mechanical work)", Unbounded{});
  task("fitness_straightness_weight", config.fitness_straightness_weight,
       "beyond the paper: minus this x the final lateral offset (ul) is added to the fitness", Range{0.0, 1e6});
  task("fitness_uprightness_weight", config.fitness_uprightness_weight,
       "beyond the paper: this x the waist's mean uprightness (cosine of its tilt) is added to the fitness", Range{0.0, 1e6});
  task("fitness_clearance_weight", config.fitness_clearance_weight,
       "beyond the paper: this x the swing feet's mean clearance above the ground (ul) is added to the fitness",
       Range{0.0, 1e6});
  task("stop_fell", config.stop_fell, "the early stop 'fell' (true: on, the paper's)", Unbounded{});
  task("stop_twisted", config.stop_twisted, "the early stop 'twisted' (true: on, the paper's)", Unbounded{});
  task("stop_running", config.stop_running, "the early stop 'running' (true: on, the paper's)", Unbounded{});
  task("terrain", config.terrain, "beyond the paper: the ground, flat (the paper's), slope, bumps, steps or bars",
       Unbounded{});
  task("slope_deg", config.slope_deg, "with terrain slope: its angle, degrees, + uphill ahead", Range{-45.0, 45.0});
  task("terrain_first_ul", config.terrain_first_ul, "with bumps or steps: flat ground up to this far ahead of the start",
       Range{0.0, 1e3});
  task("bump_height_ul", config.bump_height_ul, "with bumps: the highest bump", Range{1e-4, 10.0});
  task("bump_wavelength_ul", config.bump_wavelength_ul, "with bumps: from one bump to the next", Range{0.05, 100.0});
  task("bump_seed", config.bump_seed, "with bumps: the seed of their heights", Range{0, 1000000000});
  task("terrain_length_ul", config.terrain_length_ul, "with bumps: how far ahead they reach", Range{1.0, 1e4});
  task("step_height_ul", config.step_height_ul, "with steps: each step's rise (negative: down)", Range{-10.0, 10.0});
  task("step_length_ul", config.step_length_ul, "with steps: each step's length along the path", Range{0.05, 1e3});
  task("step_count", config.step_count, "with steps: how many", Range{1, 100000});
  task("bar_height_ul", config.bar_height_ul, "with terrain bars: their height", Range{0.0, 10.0});
  task("bar_depth_ul", config.bar_depth_ul, "with bars: each bar's depth along the walking direction", Range{1e-3, 10.0});
  task("bar_first_ul", config.bar_first_ul, "with bars: the first bar's near face, ahead of the start", Range{-1e3, 1e3});
  task("bar_spacing_ul", config.bar_spacing_ul, "with bars: from one bar's near face to the next's", Range{1e-3, 1e3});
  task("bar_count", config.bar_count, "with bars: how many", Range{1, 100000});
}

// Calls visit(part, name, field, help, range) for every field of `config` (const or not), part by
// part; the range is the one ModelConfig::validate enforces.
template <typename Config, typename Visitor>
void visit_model_parts(Config& config, Visitor&& visit) {
  const auto in = [&](ModelPart part) {
    return [&visit, part](const char* name, auto& field, const char* help, const auto& range) {
      visit(part, name, field, help, range);
    };
  };
  const auto body = in(ModelPart::kBodyAndWorld), task = in(ModelPart::kTask), protocol = in(ModelPart::kProtocol);
  const auto per_batch = in(ModelPart::kRound), policy = in(ModelPart::kPolicy);
  visit_body_fields(config, body);
  visit_world_fields(config, body);
  visit_controller_fields(config, body);
  visit_task_fields(config, task);
  protocol("evaluation_noise_force", config.evaluation_noise_force,
        "beyond the paper: random waist force per step, each component up to this, um ul/s^2 (0: none)", Range{0.0, 1e4});
  protocol("evaluation_noise_trials", config.evaluation_noise_trials, "noisy walks making the fitness", Range{1, 64});
  protocol("evaluation_trials_fitness", config.evaluation_trials_fitness,
        "beyond the paper: the noisy walks' fitness, their mean or the worst (shortest) walk's distance", Unbounded{});
  protocol("evaluation_push_force", config.evaluation_push_force,
        "beyond the paper: largest random waist push in noisy walks, one per interval, um ul/s^2 (0: none)", Range{0.0, 1e4});
  protocol("evaluation_push_interval_steps", config.evaluation_push_interval_steps,
        "with pushes: one push in each interval of this many steps, in its second half", Range{2, 1000000});
  protocol("evaluation_push_steps", config.evaluation_push_steps, "with pushes: steps each push lasts", Range{1, 100000});
  protocol("evaluation_friction_spread", config.evaluation_friction_spread,
        "beyond the paper: in noisy walks the ground friction becomes friction_mu x a factor uniform in "
        "[1 - spread, 1 + spread], drawn afresh each interval (0: unchanged)",
        Range{0.0, 0.95});
  protocol("evaluation_friction_interval_steps", config.evaluation_friction_interval_steps,
        "with friction changes: a new friction at the first step and every this many steps", Range{1, 1000000});
  protocol("evaluation_clean_trials", config.evaluation_clean_trials,
        "beyond the paper: of the noisy walks, the first this many without noise or pushes", Range{0, 63});
  policy("evaluation_noise_resample", config.evaluation_noise_resample,
        "beyond the paper: draw the noise afresh each generation and re-evaluate the survivors with it", Unbounded{});
  per_batch("evaluation_noise_round", config.evaluation_noise_round,
        "the round mixed into the noise seed (set per generation by the master under resample; 0: genes alone)",
        Range{0, 1000000000});
  policy("evaluation_cutoff_factor", config.evaluation_cutoff_factor,
        "beyond the paper, a heuristic: cut a walk off once it cannot pass the worst survivor going this many times "
        "the best survivor's mean speed (0: off; else at least 1)",
        Range{0.0, 1e3});
  per_batch("evaluation_cutoff_threshold_ul", config.evaluation_cutoff_threshold_ul,
        "the cut-off's threshold, the worst survivor's fitness (set per generation by the master)", Range{-1e9, 1e9});
  per_batch("evaluation_cutoff_speed_ul_per_step", config.evaluation_cutoff_speed_ul_per_step,
        "the cut-off's speed (set per generation by the master; 0: no cut-off)", Range{0.0, 1e12});
}

// Calls visit(name, field, help, range) for every field of `config`, whatever its part.
template <typename Config, typename Visitor>
void visit_model_fields(Config& config, Visitor&& visit) {
  visit_model_parts(config, [&](ModelPart, const char* name, auto& field, const char* help, const auto& range) {
    visit(name, field, help, range);
  });
}

}  // namespace bipedevo
