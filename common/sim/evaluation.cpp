#include "common/sim/evaluation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/sim/controllers.h"
#include "common/sim/gait_descriptors.h"
#include "common/sim/urdf_body.h"
#include "common/util/digest.h"

namespace bipedevo {
namespace {

constexpr std::array<const char*, kStopReasonCount> kStopNames{"completed", "fell", "twisted", "running", "unstable", "hopeless"};

double sagittal_position(const BipedState& state, DistanceMeasure measure) {
  return measure == DistanceMeasure::kWaist ? state.waist.x : state.centre_of_mass.x;
}

}  // namespace

std::string to_string(StopReason stop) { return kStopNames[static_cast<std::size_t>(stop)]; }

StopReason stop_reason_from_string(const std::string& text) {
  for (std::size_t i = 0; i < kStopNames.size(); ++i) {
    if (text == kStopNames[i]) return static_cast<StopReason>(i);
  }
  throw std::invalid_argument("unknown stop reason \"" + text + "\"");
}

MotorOutputs initial_commands(const BipedModel& model, std::span<const double> genes, const GenomeLayout& layout) {
  // Leg by leg: a left leg's knee, hip roll, hip pitch; a right leg's hip pitch, hip roll, knee
  // (the paper's order for the biped); a leg of other than three joints trunk to foot.
  MotorOutputs initial{};
  const int offset = layout.initial_commands_offset();
  if (model.leg_joints != 3) {
    const int n = model.leg_joints;
    for (int leg = 0; leg < model.legs(); ++leg) {
      for (int a = 0; a < n; ++a) {
        initial[static_cast<std::size_t>(leg)][static_cast<std::size_t>(a)] = genes[static_cast<std::size_t>(offset + n * leg + a)];
      }
    }
    return initial;
  }
  constexpr std::array<LegJoint, 3> kLeftOrder{LegJoint::kKnee, LegJoint::kHipRoll, LegJoint::kHipPitch};
  constexpr std::array<LegJoint, 3> kRightOrder{LegJoint::kHipPitch, LegJoint::kHipRoll, LegJoint::kKnee};
  for (int leg = 0; leg < model.legs(); ++leg) {
    const auto& order = model.lateral_sign(leg) > 0 ? kLeftOrder : kRightOrder;
    for (int k = 0; k < 3; ++k) {
      initial[static_cast<std::size_t>(leg)][static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] =
          genes[static_cast<std::size_t>(offset + 3 * leg + k)];
    }
  }
  return initial;
}

JointTargets joint_targets(const BipedModel& model, const MotorOutputs& outputs) {
  JointTargets targets{};
  for (int i = 0; i < model.legs(); ++i) {
    for (int k = 0; k < model.leg_joints; ++k) targets[i][k] = model.command_range(k).from_unit(outputs[i][k]);
  }
  return targets;
}

NetworkController::NetworkController(const BipedModel& model, std::span<const double> genes, Controller controller)
    : model_(&model), controller_(controller) {
  const double scale = model.config.weight_scale;
  const int legs = model.legs();
  const GenomeLayout layout = layout_for(controller, legs / 2, model.leg_joints);
  if (layout.networks == 1) {
    body_weights_.emplace(MonolithicWeights::decode(genes, layout, 0, scale));
    body_.emplace(*body_weights_);
  } else if (layout.outputs != 3) {
    for (int set = 0; set < layout.weight_sets(); ++set) {
      chain_weights_.push_back(LegNetworkWeights::decode(genes, layout, set, scale));
    }
    for (int leg = 0; leg < legs; ++leg) chain_legs_.emplace_back(chain_weights_[static_cast<std::size_t>(leg / 2)]);
  } else {
    // One weight block per pair of legs; every leg runs its own network of its pair's weights.
    for (int set = 0; set < layout.weight_sets(); ++set) {
      leg_weights_.push_back(RhythmGeneratorWeights::decode(genes, layout, set, scale));
    }
    for (int leg = 0; leg < legs; ++leg) legs_.emplace_back(leg_weights_[static_cast<std::size_t>(leg / 2)]);
  }
  initial_ = initial_commands(model, genes, layout);
}

double NetworkController::unit_angle(const BipedState& state, int leg, int axis) const {
  return model_->range(axis).to_unit(state.angle_rad[leg][axis]);
}

JointTargets NetworkController::commands(int step, const BipedState& state, MotorOutputs& outputs) {
  if (step < model_->config.initial_command_steps) {
    outputs = initial_;
  } else if (body_) {
    step_monolithic(state, outputs);
  } else if (!chain_legs_.empty()) {
    step_legs(chain_legs_, state, outputs);
  } else {
    step_legs(legs_, state, outputs);
  }
  return joint_targets(*model_, outputs);
}

void NetworkController::step_monolithic(const BipedState& state, MotorOutputs& outputs) {
  std::array<double, 8> in{};
  for (Side side : kSides) {
    const int i = static_cast<int>(side);
    for (int k = 0; k < 3; ++k) in[3 * i + k] = unit_angle(state, i, k);
    in[6 + i] = state.contact[i] ? 1.0 : -1.0;
  }
  const MonolithicNetwork::Outputs o = body_->step(in);
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) outputs[i][k] = o[3 * i + k];
  }
}

void NetworkController::global_inputs(const BipedState& state, int i, double feet_x, std::span<double> in) const {
  const double limit = model_->config.twist_limit_rad;
  if (model_->config.heading_input == HeadingInput::kMirrored) {
    const double towards_own_side = model_->lateral_sign(i) * state.heading_rad;  // + = left turn
    in[0] = std::clamp(towards_own_side, -limit, limit);
  } else {
    in[0] = std::min(std::abs(state.heading_rad), limit);
  }
  const double gain = model_->config.global_position_gain;
  if (model_->config.global_position_frame == PositionFrame::kBody) {
    in[1] = gain * (state.waist.x - feet_x);
    in[2] = gain * (state.foot[i].x - state.waist.x);
  } else {
    in[1] = gain * state.waist.x;
    in[2] = gain * state.foot[i].x;
  }
}

template <typename Network>
void NetworkController::step_legs(std::vector<Network>& networks, const BipedState& state, MotorOutputs& outputs) {
  const int legs = state.legs;
  // The other legs' hidden outputs of the previous step, their mean (read only by contralateral
  // networks; for the biped, the other leg's).
  const bool contralateral = controller_ == Controller::kContralateral;
  PerLeg<RhythmGenerator::Hidden> others;
  if (contralateral) {
    for (int i = 0; i < legs; ++i) {
      int count = 0;
      for (int j = 0; j < legs; ++j) {
        if (j == i) continue;
        others[i] = count == 0 ? networks[j].hidden() : RhythmGenerator::Hidden(others[i] + networks[j].hidden());
        ++count;
      }
      if (count > 1) others[i] *= 1.0 / count;
    }
  }
  // The feet's mean sagittal position (global sensing in the body frame).
  double feet_x = state.foot[0].x;
  for (int i = 1; i < legs; ++i) feet_x += state.foot[i].x;
  feet_x *= 1.0 / legs;
  for (int i = 0; i < legs; ++i) {
    // Inputs: the leg's joint angles (the paper's: hip roll, hip pitch, knee), scaled to [-1, 1],
    // foot contact (+1 / -1), and with global sensing: waist orientation (heading_input), waist
    // and own foot sagittal position.
    const int joints = model_->leg_joints;
    std::array<double, kMaxLegJoints + 4> in{};
    for (int k = 0; k < joints; ++k) in[static_cast<std::size_t>(k)] = unit_angle(state, i, k);
    in[static_cast<std::size_t>(joints)] = state.contact[i] ? 1.0 : -1.0;
    std::size_t n = static_cast<std::size_t>(joints) + 1;
    if (controller_ == Controller::kGlobal) {
      global_inputs(state, i, feet_x, std::span<double>(in.data() + n, 3));
      n += 3;
    }
    const typename Network::Outputs o = networks[static_cast<std::size_t>(i)].step(
        std::span<const double>(in.data(), n), contralateral ? &others[i] : nullptr);
    for (int k = 0; k < joints; ++k) outputs[i][k] = o[k];
  }
}

namespace {

// The task's early stop a step's state calls for, if any, in order: a fall, a twist, running
// (each as the task switches it).
std::optional<StopReason> task_stop(const ModelConfig& c, const BipedState& state, const BipedWorld& world,
                                    double fall_height, int airborne) {
  if (c.stop_fell && state.waist.z - world.ground().height(state.waist.x, state.waist.y) < fall_height) {
    return StopReason::kFell;
  }
  if (c.stop_twisted && std::abs(state.heading_rad) > c.twist_limit_rad) return StopReason::kTwisted;
  if (c.stop_running && airborne >= c.airborne_steps_limit) return StopReason::kRunning;
  return std::nullopt;
}

// The mean clearance above the ground of the feet off it (0 when every foot touches).
double swing_clearance(const BipedState& state) {
  double sum = 0;
  int swinging = 0;
  for (int i = 0; i < state.legs; ++i) {
    if (state.contact[i]) continue;
    sum += std::max(0.0, state.foot_clearance[i]);
    ++swinging;
  }
  return swinging > 0 ? sum / swinging : 0.0;
}

}  // namespace

double task_fitness(const ModelConfig& c, const WalkMeasures& walk) {
  double fitness = walk.distance;
  if (c.fitness == FitnessMeasure::kSpeed) fitness = walk.steps > 0 ? walk.distance / (walk.steps * c.time_step_s) : 0;
  // A walk that did no work is scored as one that did a tiny amount: its sign stays its distance's.
  if (c.fitness == FitnessMeasure::kDistancePerEnergy) fitness = walk.distance / std::max(walk.work, 1e-9);
  return fitness - c.fitness_straightness_weight * std::abs(walk.lateral) +
         c.fitness_uprightness_weight * walk.uprightness + c.fitness_clearance_weight * walk.clearance;
}

EvaluationResult simulate(const BipedModel& model, CommandSource& source, int steps, TraceSink* trace,
                          StepHook* hook, const Cutoff* cutoff) {
  const ModelConfig& c = model.config;
  BipedWorld world(model);
  BipedState state = world.state();
  const BipedState start_state = state;
  // Sec. 3.3: at the start the haptic sensors read 1 (the feet rest on the ground).
  for (int i = 0; i < state.legs; ++i) state.contact[i] = true;
  const double start = sagittal_position(state, c.distance);
  const double fall_height = c.fall_height_fraction * model.knee_height_ul;

  EvaluationResult result;
  int airborne = 0;
  double uprightness = 0, work = 0, clearance = 0;  // summed over the steps (the task's terms)
  MotorOutputs motor{};
  const bool poses = trace != nullptr && trace->want_poses();
  if (trace != nullptr) trace->begin(world);
  for (int step = 0; step < steps; ++step) {
    const JointTargets targets = source.commands(step, state, motor);
    world.command(targets, state);
    if (hook != nullptr) hook->before_step(step, world);
    world.step();
    state = world.state();
    result.steps = step + 1;
    if (trace != nullptr) {
      trace->record(TraceRow{.step = step, .time_s = (step + 1) * c.time_step_s, .state = state,
                             .targets = targets, .motor = motor,
                             .bodies = poses ? world.body_poses() : BodyPoses{}});
    }
    // Early stops, in order: a broken simulation, a fall, a twist, running, the cut-off.
    if (!state.finite || state.max_distance > c.unstable_distance_ul || state.max_speed > c.unstable_speed_ul_per_s) {
      result.stop = StopReason::kUnstable;
      result.fitness = 0;
      return result;
    }
    airborne = std::any_of(state.contact.begin(), state.contact.begin() + state.legs, [](bool touching) { return touching; })
                   ? 0
                   : airborne + 1;
    uprightness += state.waist_up_z;
    work += world.joint_power() * c.time_step_s;
    if (c.fitness_clearance_weight != 0) clearance += swing_clearance(state);
    if (const std::optional<StopReason> stop = task_stop(c, state, world, fall_height, airborne)) {
      result.stop = *stop;
      break;
    }
    if (cutoff != nullptr && result.steps < steps &&
        sagittal_position(state, c.distance) - start + (steps - result.steps) * cutoff->speed_ul_per_step <=
            cutoff->threshold_ul) {
      result.stop = StopReason::kHopeless;
      break;
    }
  }
  result.fitness = sagittal_position(state, c.distance) - start;
  if (!c.distance_fitness()) {
    const double lateral = c.distance == DistanceMeasure::kWaist ? state.waist.y - start_state.waist.y
                                                                 : state.centre_of_mass.y - start_state.centre_of_mass.y;
    const double per_step = 1.0 / std::max(1, result.steps);
    result.fitness = task_fitness(c, {.distance = result.fitness, .steps = result.steps, .work = work,
                                      .uprightness = uprightness * per_step, .lateral = lateral,
                                      .clearance = clearance * per_step});
  }
  return result;
}

WaistNoise::WaistNoise(double force, std::uint64_t seed) : force_(force), state_(seed) {}

void WaistNoise::before_step(int /*step*/, BipedWorld& world) {
  const double x = force_ * (2 * unit_interval(splitmix64(state_)) - 1);
  const double y = force_ * (2 * unit_interval(splitmix64(state_)) - 1);
  world.push_waist({x, y, 0});
}

void WaistPush::before_step(int step, BipedWorld& world) {
  if (step >= from_ && step < until_) world.push_waist(force_);
}

WaistPushes::WaistPushes(double force, int interval, int duration, std::uint64_t seed)
    : force_(force), interval_(interval), duration_(duration), state_(seed) {}

void WaistPushes::before_step(int step, BipedWorld& world) {
  if (step % interval_ == 0) {
    const int half = interval_ / 2;
    const int start = step + half + static_cast<int>(unit_interval(splitmix64(state_)) * (interval_ - half));
    const double angle = 2 * std::numbers::pi * unit_interval(splitmix64(state_));
    const double size = force_ * unit_interval(splitmix64(state_));
    push_ = WaistPush(start, duration_, {size * std::cos(angle), size * std::sin(angle), 0});
  }
  push_.before_step(step, world);
}

FrictionChanges::FrictionChanges(double spread, int interval, std::uint64_t seed)
    : spread_(spread), interval_(interval), state_(seed) {}

void FrictionChanges::before_step(int step, BipedWorld& world) {
  if (step % interval_ == 0) world.set_friction_scale(1 + spread_ * (2 * unit_interval(splitmix64(state_)) - 1));
}

namespace {

// Another splitmix64 stream from a trial's noise seed, one per `salt`.
std::uint64_t noise_stream(std::uint64_t noise_seed, std::uint64_t salt) {
  std::uint64_t state = noise_seed ^ salt;
  return splitmix64(state);
}

}  // namespace

std::uint64_t push_seed(std::uint64_t noise_seed) { return noise_stream(noise_seed, 0xd1b54a32d192ed03ULL); }

std::uint64_t friction_seed(std::uint64_t noise_seed) { return noise_stream(noise_seed, 0x8bb84b93962eacc9ULL); }

std::uint64_t noise_seed(std::span<const double> genes, int trial, int round) {
  std::uint64_t hash = kFnv1aOffset;
  for (double gene : genes) {
    // By value: -0.0 (round_gene(-0.004)) is the gene 0.0, as for the networks and the fitness cache.
    const double value = gene == 0.0 ? 0.0 : gene;
    hash = fnv1a(hash, std::string_view(reinterpret_cast<const char*>(&value), sizeof value));
  }
  if (round != 0) hash = fnv1a(hash, std::string_view(reinterpret_cast<const char*>(&round), sizeof round));
  std::uint64_t state = hash + static_cast<std::uint64_t>(trial);
  return splitmix64(state);
}

namespace {

// The evaluation of evaluate_genome on a built biped: one walk, or the noisy trials.
EvaluationResult simulate_trials(const BipedModel& model, std::span<const double> genes,
                                 const EvaluationSettings& settings, TraceSink* trace);

}  // namespace

EvaluationResult evaluate_genome(std::span<const double> genes, const EvaluationSettings& settings, TraceSink* trace) {
  const Controller controller = settings.controller;
  const ModelConfig& config = settings.model;
  const int steps = settings.steps;
  validate_genes(genes, controller, settings.body ? settings.body->pairs() : 1, settings.body ? settings.body->leg_joints() : 3);
  config.validate();
  if (settings.descriptors && settings.body && settings.body->leg_count() != 2) {
    throw std::invalid_argument("the gait descriptors are a biped's; body '" + settings.body->name + "' has " +
                                std::to_string(settings.body->leg_count()) + " legs");
  }
  if (steps < 1) throw std::invalid_argument("steps must be at least 1, got " + std::to_string(steps));
  const BipedModel model = settings.body ? BipedModel::from_plan(config, *settings.body)
                                         : BipedModel::build(config, decode_morphology(genes, controller, config));
  // The first trial's rows go to the trace and, if asked for, to the descriptors' recorder.
  std::optional<GaitRecorder> gait;
  TraceFanOut sinks;
  if (settings.descriptors) {
    sinks.add(gait.emplace());
    if (trace != nullptr) sinks.add(*trace);
    trace = &sinks;
  }
  EvaluationResult result = simulate_trials(model, genes, settings, trace);
  if (gait) result.descriptors = gait->descriptors();
  return result;
}

namespace {

EvaluationResult simulate_trials(const BipedModel& model, std::span<const double> genes,
                                 const EvaluationSettings& settings, TraceSink* trace) {
  const Controller controller = settings.controller;
  const ModelConfig& config = settings.model;
  const int steps = settings.steps;
  const bool cut = config.evaluation_cutoff_speed_ul_per_step > 0;
  if (!config.noisy_evaluation()) {
    const std::unique_ptr<CommandSource> source = kind_of(controller).make(model, genes, controller);
    const Cutoff cutoff{config.evaluation_cutoff_threshold_ul, config.evaluation_cutoff_speed_ul_per_step};
    return simulate(model, *source, steps, trace, nullptr, cut ? &cutoff : nullptr);
  }
  // Under noise: the mean fitness of the trials, or under TrialsFitness::kWorst the least; steps
  // and stop of the one that went least far.
  // The trace, if asked for, is the first trial's. With the cut-off, a trial stops once the mean
  // could no longer pass the threshold even if the trials left went at the cut-off speed; the
  // trials after it are not run and the fitness is the distance so far over the trial count.
  const int trials = config.evaluation_noise_trials;
  EvaluationResult worst;
  double total = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::unique_ptr<CommandSource> source = kind_of(controller).make(model, genes, controller);
    const std::uint64_t seed = noise_seed(genes, trial, config.evaluation_noise_round);
    WaistNoise noise(config.evaluation_noise_force, seed);
    WaistPushes pushes(config.evaluation_push_force, config.evaluation_push_interval_steps,
                       config.evaluation_push_steps, push_seed(seed));
    FrictionChanges friction(config.evaluation_friction_spread, config.evaluation_friction_interval_steps,
                             friction_seed(seed));
    StepHooks hooks;
    const bool clean = trial < config.evaluation_clean_trials;
    if (!clean && config.evaluation_noise_force > 0) hooks.add(&noise);
    if (!clean && config.evaluation_push_force > 0) hooks.add(&pushes);
    if (!clean && config.evaluation_friction_spread > 0) hooks.add(&friction);
    const double speed = config.evaluation_cutoff_speed_ul_per_step;
    const Cutoff cutoff{.threshold_ul = trials * config.evaluation_cutoff_threshold_ul - total -
                                        static_cast<double>(trials - 1 - trial) * steps * speed,
                        .speed_ul_per_step = speed};
    const EvaluationResult r =
        simulate(model, *source, steps, trial == 0 ? trace : nullptr, &hooks, cut ? &cutoff : nullptr);
    total += r.fitness;
    if (trial == 0 || r.fitness < worst.fitness) worst = r;
    if (r.stop == StopReason::kHopeless) {
      worst = r;
      break;
    }
  }
  if (config.evaluation_trials_fitness == TrialsFitness::kMean) worst.fitness = total / trials;
  return worst;
}

}  // namespace

GenomeLayout genome_layout(const EvaluationSettings& settings) {
  return layout_for(settings.controller, settings.body ? settings.body->pairs() : 1,
                    settings.body ? settings.body->leg_joints() : 3);
}

EvaluationSettings evaluation_settings(const std::string& controller, std::int64_t steps, ModelConfig model) {
  EvaluationSettings settings{.controller = controller_from_string(controller), .model = std::move(model)};
  if (steps < 1 || steps > kMaxSteps) {
    throw std::invalid_argument("steps must be in [1, " + std::to_string(kMaxSteps) + "], got " +
                                std::to_string(steps));
  }
  settings.steps = static_cast<int>(steps);
  return settings;
}

namespace {

nlohmann::json settings_object(const std::string& text) {
  try {
    return text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("model settings are not valid JSON: ") + error.what());
  }
}

ModelConfig model_of(const nlohmann::json& j) {
  ModelConfig model;
  from_json(j, model);
  model.validate();
  return model;
}

}  // namespace

ModelConfig parse_model_json(const std::string& text) { return model_of(settings_object(text)); }

std::string settings_json(const ModelConfig& model, const BodyPlan* body) {
  nlohmann::json j = model;
  if (body != nullptr) j["body_urdf"] = to_urdf(*body);
  return j.dump();
}

SentSettings parse_settings_json(const std::string& text) {
  nlohmann::json j = settings_object(text);
  SentSettings out;
  if (j.is_object() && j.contains("body_urdf")) {
    if (!j["body_urdf"].is_string()) throw std::invalid_argument("\"body_urdf\" must be a URDF document as a string");
    out.body = std::make_shared<const BodyPlan>(body_from_urdf(j["body_urdf"].get<std::string>(), "the sent body"));
    j.erase("body_urdf");
  }
  out.model = model_of(j);
  return out;
}

}  // namespace bipedevo
