// The biped's model and simulation settings: every number of the paper's Table 1 and of the
// simulation, with the paper's value (or the documented choice, docs/MODEL.md) as default.
// A genome means something only under the settings it was evolved with, so these settings
// travel with every genome file, every request and every result.
#pragma once

#include <cstdint>
#include <numbers>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace bipedevo {

// The longest evaluation any program accepts (steps).
inline constexpr int kMaxSteps = 10'000'000;

// How long the legs are and how wide the waist is (SPEC ambiguity "limb length").
enum class LimbReading {
  kSocketRadii,  // legs and waist 8 socket radii = 1.6 ul (the lab's later code base): default
  kTable1,       // legs and waist h = w = 8 ul, as Table 1 is written
};

// Which point's sagittal displacement is the fitness ("the distance of the biped").
enum class DistanceMeasure {
  kCentreOfMass,  // whole-body centre of mass: default (docs/MODEL.md)
  kWaist,         // the waist's centre
};

// Where the constraints' softness and error reduction come from (docs/MODEL.md, "The paper's
// simulator's defaults").
enum class ConstraintDefaults {
  kOde,         // world_erp / world_cfm and contact_soft_erp / contact_soft_cfm as set: default
  // MathEngine's published defaults mapped to ODE: every row (joint, stop, motor, contact) gets
  // CFM = epsilon x time step / mass scale and ERP = gamma (kMathEngine* below).
  kMathEngine,
};
// MathEngine Dynamics Toolkit defaults (MdtDefaults.h, Karma 1.2, 2002): world epsilon, scaled by
// 1 / massScale, and gamma; the mass scale is the model's mass unit (1 um, a socket).
inline constexpr double kMathEngineEpsilon = 0.01;
inline constexpr double kMathEngineGamma = 0.2;
inline constexpr double kMathEngineMassScaleUm = 1.0;

// Which ODE stepper advances the world.
enum class Solver { kStep, kQuickStep };

// ODE's friction at the ground contacts (docs/MODEL.md, "Contacts"): approx1 = Coulomb, the
// friction bound mu x the normal force (default); pyramid = ODE's plain friction pyramid, whose
// bound is mu itself, a force (um ul/s^2), whatever the load.
enum class FrictionModel { kApprox1, kPyramid };

// How Eq. (1) becomes a joint torque (docs/MODEL.md, "Actuators").
enum class Actuator {
  kVelocityMotor,   // ODE's joint motor: reaches k (theta_d - theta) within one step, |torque| <= max: default
  // Eq. (1) with a finite feedback gain I: torque I (k (theta_d - theta) - omega), |torque| <=
  // max, solved implicitly by ODE as the motor's constraint force mixing 1/I.
  kCompliantMotor,
};

// What global sensing's waist-orientation input (WO, Sec. 3.2) tells each leg's network.
enum class HeadingInput {
  kMagnitude,  // |heading| clamped to [0, twist limit], the same for both legs (Sec. 3.2's range): default
  // The heading as a turn towards the leg's own side, clamped to +-twist limit: +h for the left
  // network, -h for the right, so a veer is something the identical networks can correct.
  kMirrored,
};

// How a noisy evaluation's walks make its fitness (docs/MODEL.md).
enum class TrialsFitness {
  kMean,   // the mean distance of the walks: default
  kWorst,  // the shortest walk's distance: a genome counts as far as its worst walk goes
};

// Where global sensing's waist (WP) and foot (FP) sagittal positions are measured from (Sec. 3.2).
enum class PositionFrame {
  kWorld,  // from the start, as the text reads (they grow with the distance walked): default
  // From the body: WP is the waist ahead of the feet's midpoint, FP the leg's own foot ahead of
  // the waist. Both repeat with the gait cycle instead of growing, and WP - FP is unchanged in
  // meaning ("the difference between the two ... to detect the phase of the gait cycle").
  kBody,
};

// What a walk's fitness measures (the task, docs/MODEL.md "The task").
enum class FitnessMeasure {
  kDistance,           // the sagittal distance walked, the paper's: default
  kSpeed,              // that distance over the time walked (ul/s)
  kDistancePerEnergy,  // that distance over the joints' mechanical work, sum |torque x speed| dt
};

// The ground the walk is on (the task, docs/MODEL.md "The task").
enum class Terrain {
  kFlat,   // ODE's plane, the paper's ground: default
  kSlope,  // the plane tilted by slope_deg about the lateral axis, uphill ahead (gravity tilted)
  kBumps,  // an ODE heightfield of random bumps, bump_height_ul high every bump_wavelength_ul
  kSteps,  // a staircase of boxes step_height_ul high and step_length_ul long, up ahead
  kBars,   // boxes lying across the path (bar_*): the clearance test of issue 48
};

// ModelConfig in five parts (docs/MODEL.md), each a type of its own; a genome file, config.json
// and every message still carry them as one flat set of settings, so old files keep their meaning.
//
// The body, the world and the controller's wiring: what the paper (Table 1, Sec. 3) and the
// simulator define.
struct BodyAndWorld {
  // --- Body (Table 1); lengths in ul, masses in um. ---
  LimbReading limb_reading = LimbReading::kSocketRadii;
  double socket_radius_ul = 0.2;
  double socket_mass_um = 1.0;
  double foot_radius_ul = 0.4;
  double foot_width_ul = 0.8;
  double foot_mass_um = 1.0;
  // Evolved ranges of the limb and waist radii and masses.
  double limb_radius_min_ul = 0.04;
  double limb_radius_max_ul = 0.16;
  double limb_mass_min_um = 0.1;
  double limb_mass_max_um = 0.4;

  // --- Joint ranges (Table 1 / text), radians. Knee: flexion is negative. ---
  double knee_min_rad = -std::numbers::pi / 2;
  double knee_max_rad = 0.0;
  // Beyond the paper: the knee's commanded range (network output or initial command in [-1, 1])
  // reaches this far past the straight stop, so that a saturated output commands an angle beyond
  // the stop and the motor presses the knee onto it ("actively locked ... at 0 degrees", Sec. 5.1).
  // 0: the output's range is the joint's range, as the text reads ("scaled to fit the range").
  double knee_command_overshoot_rad = 0.0;
  double hip_pitch_min_rad = -std::numbers::pi / 7;
  double hip_pitch_max_rad = std::numbers::pi / 7;
  // Table 1's [-pi/10, pi/12] (the text says [-pi/12, pi/12]). Negative = adduction.
  double hip_roll_min_rad = -std::numbers::pi / 10;
  double hip_roll_max_rad = std::numbers::pi / 12;
  // Restitution at the joint stops.
  double stop_bounce = 0.2;
  // ODE applies a motor's full torque as a kick when its joint sits on a stop; this scales
  // that kick (ODE's dParamFudgeFactor). At 1 a knee resting on its straight stop jumps.
  double stop_fudge_factor = 0.0;

  // --- Actuators, Eq. (1): target velocity = motor_gain * (theta_d - theta), |torque| <= max.
  double motor_gain_per_s = 3.0;
  double torque_max = 150.0;
  Actuator actuator = Actuator::kVelocityMotor;
  // Eq. (1)'s feedback gain I, um ul^2/s (used by the compliant_motor actuator only).
  double actuator_feedback_gain = 100.0;

  // --- World and contact. ---
  double gravity_ul_per_s2 = 9.8;
  double time_step_s = 0.004;
  Solver solver = Solver::kStep;
  int quickstep_iterations = 20;
  double world_erp = 0.2;
  double world_cfm = 1e-5;
  ConstraintDefaults constraint_defaults = ConstraintDefaults::kOde;
  double friction_mu = 1.0;
  FrictionModel friction_model = FrictionModel::kApprox1;
  // Velocity damping of every body (ODE's world damping, fraction per step; 0: none, the paper).
  double linear_damping = 0.0;
  double angular_damping = 0.0;
  // Viscous joint friction: a torque -joint_damping x angular velocity at every joint axis,
  // um ul^2/s per rad/s (0: none, the paper).
  double joint_damping = 0.0;
  double contact_soft_erp = 0.2;
  double contact_soft_cfm = 1e-4;
  // Ground contact restitution (ODE's dContactBounce: 0 none, the paper; 1 fully elastic) for
  // approach speeds above contact_bounce_velocity_ul_s.
  double contact_bounce = 0.0;
  double contact_bounce_velocity_ul_s = 0.1;
  double contact_surface_layer_ul = 0.005;
  int max_contacts_per_geom = 4;
  // --- Controller and evaluation. ---
  // Steps during which the genome's six initial commands drive the joints (Sec. 3.3).
  int initial_command_steps = 10;
  // Genes are used as weights times this factor.
  double weight_scale = 1.0;
  // Global sensing's waist and foot sagittal positions (Sec. 3.2: "proportional to position
  // without further normalization"; the constant is not given) enter the networks times this.
  double global_position_gain = 1.0;
  HeadingInput heading_input = HeadingInput::kMagnitude;
  PositionFrame global_position_frame = PositionFrame::kWorld;
  // Waist turned further than this from its initial heading: "twisted".
  double twist_limit_rad = 0.9;
  // Both feet off the ground for this many consecutive steps: "running".
  int airborne_steps_limit = 3;
  // Waist centre below this fraction of the knees' initial height: "fell".
  double fall_height_fraction = 1.0;
  DistanceMeasure distance = DistanceMeasure::kCentreOfMass;
  // Any body farther than this from the origin, or faster than the speed limit: "unstable".
  double unstable_distance_ul = 1e4;
  double unstable_speed_ul_per_s = 1e3;

  // Leg and waist lengths implied by limb_reading.
  [[nodiscard]] double limb_length_ul() const;
  [[nodiscard]] double waist_width_ul() const;

  friend bool operator==(const BodyAndWorld&, const BodyAndWorld&) = default;
};

// The evaluation protocol beyond the paper's one clean walk: noisy walks, pushes, friction changes.
struct EvaluationProtocol {
  // Beyond the paper: evaluation under noise (docs/MODEL.md). Each step a random horizontal force,
  // each component uniform in [-force, force] um ul/s^2, pushes the waist; the fitness is the mean
  // over `trials` such walks (or the shortest, evaluation_trials_fitness), each with its own noise
  // drawn from the genes (the same genome gets the same noise on any worker). 0: no noise, one
  // walk, the paper's evaluation.
  double evaluation_noise_force = 0.0;
  int evaluation_noise_trials = 1;
  TrialsFitness evaluation_trials_fitness = TrialsFitness::kMean;
  // Beyond the paper: pushes in the noisy walks (docs/MODEL.md). In each interval of
  // `interval_steps` steps, starting at a random step of its second half, a horizontal waist force
  // of random direction and of size uniform in [0, force] um ul/s^2 for `push_steps` steps: the
  // robustness test's push, at random. 0: no pushes.
  double evaluation_push_force = 0.0;
  int evaluation_push_interval_steps = 1000;
  int evaluation_push_steps = 10;
  // Beyond the paper: friction changes in the noisy walks (docs/MODEL.md). At the first step and
  // every `interval_steps` steps after, the ground friction becomes friction_mu x a factor uniform
  // in [1 - spread, 1 + spread]: the robustness test's frictions, at random, during the walk.
  // 0: the friction stays friction_mu.
  double evaluation_friction_spread = 0.0;
  int evaluation_friction_interval_steps = 1000;
  // Beyond the paper: of the noisy walks, the first this many go without waist noise or pushes
  // (the paper's walk, in the mean with the noisy ones). 0: every walk noisy.
  int evaluation_clean_trials = 0;

  // Whether an evaluation is noisy (waist noise, pushes or friction changes): then it is
  // `evaluation_noise_trials` walks.
  [[nodiscard]] bool noisy_evaluation() const {
    return evaluation_noise_force > 0 || evaluation_push_force > 0 || evaluation_friction_spread > 0;
  }

  friend bool operator==(const EvaluationProtocol&, const EvaluationProtocol&) = default;
};

// The evaluation round the master sends with each batch (never a flag; the evaluation service's
// clients send their own): the noise round and the cut-off's threshold and speed.
struct EvaluationRound {
  // The round enters the noise seed with the genes (docs/MODEL.md); under resampled noise the
  // master evaluates generation g with round g + 1 (the genome files record it); 0: the genes
  // alone, the same noise every generation.
  int evaluation_noise_round = 0;
  // The cut-off (Cutoff): a walk that could no longer pass the threshold at the speed stops
  // "hopeless"; set each generation by the master from evaluation_cutoff_factor. 0: no cut-off.
  double evaluation_cutoff_threshold_ul = 0.0;
  double evaluation_cutoff_speed_ul_per_step = 0.0;

  friend bool operator==(const EvaluationRound&, const EvaluationRound&) = default;
};

// The task: what a walk is scored on, when it stops and the ground it walks on. The default is the
// paper's: the sagittal distance, the three early stops, a flat plane.
struct Task {
  FitnessMeasure fitness = FitnessMeasure::kDistance;
  // Optional weighted terms added to the fitness: minus weight x the fitness point's final
  // lateral offset from its start (ul), plus weight x the waist's mean uprightness over the walk
  // (the cosine of its tilt from its starting attitude, 1 upright), and plus weight x the swing
  // feet's mean clearance (ul: at each step the mean height above the ground of the feet off it,
  // 0 when every foot touches, averaged over the steps).
  double fitness_straightness_weight = 0.0;
  double fitness_uprightness_weight = 0.0;
  double fitness_clearance_weight = 0.0;
  // The paper's early stops, each switchable (their thresholds: fall_height_fraction,
  // twist_limit_rad, airborne_steps_limit).
  bool stop_fell = true;
  bool stop_twisted = true;
  bool stop_running = true;

  Terrain terrain = Terrain::kFlat;
  // slope: degrees, + uphill ahead.
  double slope_deg = 0.0;
  // bumps and steps: flat ground up to this far ahead of the start, where the biped stands.
  double terrain_first_ul = 0.6;
  // bumps: heights in [0, bump_height_ul], smooth between random heights drawn (bump_seed) every
  // bump_wavelength_ul / 2 along and across the path, over terrain_length_ul ahead.
  double bump_height_ul = 0.02;
  double bump_wavelength_ul = 1.0;
  int bump_seed = 1;
  double terrain_length_ul = 100.0;
  // steps: step_count steps up, each step_height_ul higher and step_length_ul long.
  double step_height_ul = 0.02;
  double step_length_ul = 1.0;
  int step_count = 20;
  // bars (docs/MODEL.md, "Bars across the path"): `bar_count` boxes `bar_height_ul` high and
  // `bar_depth_ul` deep along the walking direction, spanning the path sideways, the first one's
  // near face at `bar_first_ul` ahead of the start, one every `bar_spacing_ul`. They are ground:
  // the feet touch them as they touch the plane.
  double bar_height_ul = 0.0;
  double bar_depth_ul = 0.05;
  double bar_first_ul = 0.6;
  double bar_spacing_ul = 1.0;
  int bar_count = 100;

  // Whether the fitness is the paper's distance alone (the cut-off bounds that distance).
  [[nodiscard]] bool distance_fitness() const {
    return fitness == FitnessMeasure::kDistance && fitness_straightness_weight == 0 && fitness_uprightness_weight == 0 &&
           fitness_clearance_weight == 0;
  }

  friend bool operator==(const Task&, const Task&) = default;
};

// The master's selection policy over the evaluations (flags of bipedevo-master only).
struct SelectionPolicy {
  // Beyond the paper: the noise afresh every generation (docs/MODEL.md). Under it the master
  // re-evaluates the survivors with the children each generation, and draws generation g's noise
  // with evaluation_noise_round = g + 1.
  bool evaluation_noise_resample = false;
  // Beyond the paper, a heuristic saving (docs/MODEL.md): with a factor k >= 1, the master sends
  // each generation the worst survivor's fitness as the threshold and k x the best survivor's mean
  // speed (its fitness over the steps) as the speed. 0: off, every walk runs out its steps.
  double evaluation_cutoff_factor = 0.0;

  friend bool operator==(const SelectionPolicy&, const SelectionPolicy&) = default;
};

// Every setting an evaluation depends on: the five parts together.
struct ModelConfig : BodyAndWorld, Task, EvaluationProtocol, EvaluationRound, SelectionPolicy {

  // Whether survivors are re-evaluated each generation under fresh noise.
  [[nodiscard]] bool resampled_evaluation() const { return evaluation_noise_resample && noisy_evaluation(); }

  // Throws std::invalid_argument naming the first bad field and its allowed range.
  void validate() const;

  friend bool operator==(const ModelConfig&, const ModelConfig&) = default;
};

// JSON form (field names as in the struct); from_json rejects unknown and mistyped fields.
void to_json(nlohmann::json& j, const ModelConfig& config);
void from_json(const nlohmann::json& j, ModelConfig& config);

// A short stable digest of the settings (hex), recorded with every result and genome file; over
// the settings that differ from ModelConfig{}, so adding a defaulted parameter changes no digest.
[[nodiscard]] std::string settings_fingerprint(const ModelConfig& config);

[[nodiscard]] std::string to_string(LimbReading reading);
[[nodiscard]] std::string to_string(DistanceMeasure measure);
[[nodiscard]] std::string to_string(Solver solver);
// The error reduction and constraint force mixing the world and the ground contacts get.
struct ConstraintSoftness {
  double world_erp, world_cfm, contact_erp, contact_cfm;
};
[[nodiscard]] ConstraintSoftness constraint_softness(const ModelConfig& config);

[[nodiscard]] std::string to_string(FrictionModel model);
[[nodiscard]] std::string to_string(ConstraintDefaults defaults);
[[nodiscard]] std::string to_string(Actuator actuator);
[[nodiscard]] std::string to_string(HeadingInput input);
[[nodiscard]] std::string to_string(PositionFrame frame);
[[nodiscard]] std::string to_string(TrialsFitness fitness);
[[nodiscard]] std::string to_string(FitnessMeasure measure);
[[nodiscard]] std::string to_string(Terrain terrain);
// Parse a setting's name back (throws std::invalid_argument naming the setting and its choices).
void from_string(const std::string& text, LimbReading& reading);
void from_string(const std::string& text, DistanceMeasure& measure);
void from_string(const std::string& text, Solver& solver);
void from_string(const std::string& text, FrictionModel& model);
void from_string(const std::string& text, ConstraintDefaults& defaults);
void from_string(const std::string& text, Actuator& actuator);
void from_string(const std::string& text, HeadingInput& input);
void from_string(const std::string& text, PositionFrame& frame);
void from_string(const std::string& text, TrialsFitness& fitness);
void from_string(const std::string& text, FitnessMeasure& measure);
void from_string(const std::string& text, Terrain& terrain);

}  // namespace bipedevo
