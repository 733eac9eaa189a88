// The 2000-step evaluation (Sec. 4): initial commands, then the rhythm generators; early stop
// on a fall, a twist or running; fitness = sagittal distance travelled.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/sim/biped_world.h"
#include "common/sim/genome.h"
#include "common/sim/rhythm_generator.h"

namespace bipedevo {

enum class StopReason {
  kCompleted,  // all steps simulated
  kFell,       // waist centre below the knees' initial height
  kTwisted,    // heading changed by more than twist_limit_rad
  kRunning,    // both feet off the ground for airborne_steps_limit consecutive steps
  kUnstable,   // the simulation produced NaN or bodies flew apart: fitness 0, not a crash
  kHopeless,   // cut off: it could no longer pass the survivors at the cut-off speed (Cutoff)
};
inline constexpr int kStopReasonCount = 6;

[[nodiscard]] std::string to_string(StopReason stop);
// Throws std::invalid_argument for an unknown name.
StopReason stop_reason_from_string(const std::string& text);

// What every evaluation of a run shares: the controller, the horizon, the model.
struct EvaluationSettings {
  Controller controller = Controller::kDecoupled;
  int steps = 2000;
  ModelConfig model;
  // Whether results carry the walk's gait descriptors (gait_descriptors.h); no effect on fitness.
  bool descriptors = false;
  // A body given as data (a URDF file, urdf_body.h) instead of the paper's biped built from the
  // genome's morphology genes (which it then ignores).
  std::shared_ptr<const BodyPlan> body;
};

// The genome layout of the settings' controller on their body.
[[nodiscard]] GenomeLayout genome_layout(const EvaluationSettings& settings);

// The settings a peer names, validated: a controller by name, a horizon in [1, kMaxSteps] and a
// model. Throws std::invalid_argument naming what is wrong.
EvaluationSettings evaluation_settings(const std::string& controller, std::int64_t steps, ModelConfig model);
// A model sent as JSON text (any subset of the model settings; the rest take their defaults),
// validated. Throws std::invalid_argument naming what is wrong (not JSON, an unknown setting, a
// value out of its range).
ModelConfig parse_model_json(const std::string& text);

// The settings a master sends its workers as one JSON text (EvaluationRequest.model_json): the
// model, and under "body_urdf" the body's URDF text when it is not the paper's biped (a worker
// that predates bodies refuses the unknown key rather than walk the wrong body).
[[nodiscard]] std::string settings_json(const ModelConfig& model, const BodyPlan* body);
struct SentSettings {
  ModelConfig model;
  std::shared_ptr<const BodyPlan> body;  // none: the paper's biped
};
// Reads settings_json's text, validated. Throws std::invalid_argument naming what is wrong.
SentSettings parse_settings_json(const std::string& text);

// In GaitDescriptor's order (gait_descriptors.h); NaN where a walk does not define one.
inline constexpr int kGaitDescriptorCount = 7;
using GaitDescriptors = std::array<double, kGaitDescriptorCount>;

struct EvaluationResult {
  double fitness = 0;  // ul, + is forward
  int steps = 0;       // steps simulated
  StopReason stop = StopReason::kCompleted;
  // With EvaluationSettings::descriptors: the first trial's (the clean one, if any).
  std::optional<GaitDescriptors> descriptors;
};

// Motor neuron outputs in [-1, 1], [leg][axis] (the initial commands during the first steps).
using MotorOutputs = PerLeg<PerAxis<double>>;

// What drives the joints each step: the genome's networks, or an open-loop pattern in tests.
class CommandSource {
 public:
  virtual ~CommandSource() = default;
  // Desired angles for `step`, from the sensors as of the end of the previous step.
  virtual JointTargets commands(int step, const BipedState& state, MotorOutputs& outputs) = 0;
};

// The genome's initial commands as unit values, [leg][axis] (what every kind drives the joints
// with for the first initial_command_steps steps).
[[nodiscard]] MotorOutputs initial_commands(const BipedModel& model, std::span<const double> genes,
                                            const GenomeLayout& layout);
// Unit commands [-1, 1] to desired angles, each over its joint's commanded range.
[[nodiscard]] JointTargets joint_targets(const BipedModel& model, const MotorOutputs& outputs);

// Sec. 3: the initial commands for the first steps, then one rhythm generator per leg, both legs
// of a pair with the same weights; the global variant adds waist orientation, waist and foot
// position; the contralateral one feeds each leg's hidden layer the other legs' (their mean).
class NetworkController final : public CommandSource {
 public:
  NetworkController(const BipedModel& model, std::span<const double> genes, Controller controller);
  NetworkController(const NetworkController&) = delete;  // the legs point at weights_
  NetworkController& operator=(const NetworkController&) = delete;
  JointTargets commands(int step, const BipedState& state, MotorOutputs& outputs) override;

 private:
  // A joint axis's angle scaled to [-1, 1].
  [[nodiscard]] double unit_angle(const BipedState& state, int leg, int axis) const;
  // The monolithic network's step: the six joint angles (left leg, then right), the two contacts.
  void step_monolithic(const BipedState& state, MotorOutputs& outputs);
  // The legs' networks' step, each with its own inputs (and the global or contralateral ones).
  template <typename Network>
  void step_legs(std::vector<Network>& networks, const BipedState& state, MotorOutputs& outputs);
  // Global sensing's three inputs of leg i, after its joints and contact (the paper's 4-6): waist
  // orientation, waist and own foot sagittal position.
  void global_inputs(const BipedState& state, int leg, double feet_x, std::span<double> in) const;
  const BipedModel* model_;
  Controller controller_;
  // One rhythm generator per leg (decoupled, global, contralateral), the weights one per pair, or
  // one monolithic network.
  std::vector<RhythmGeneratorWeights> leg_weights_;  // not resized once the legs point at it
  std::vector<RhythmGenerator> legs_;
  // Legs of other than three joints: the same, with as many outputs as joints.
  std::vector<LegNetworkWeights> chain_weights_;
  std::vector<LegNetwork> chain_legs_;
  std::optional<MonolithicWeights> body_weights_;
  std::optional<MonolithicNetwork> body_;
  MotorOutputs initial_{};  // initial commands as unit values, [leg][axis]
};

// One row per simulated step: everything the paper's figures 7-10 need.
struct TraceRow {
  int step = 0;
  double time_s = 0;
  BipedState state;
  JointTargets targets{};
  MotorOutputs motor{};
  BodyPoses bodies{};  // filled only for sinks that want_poses()
};

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // Once, before the first step: the world being simulated (its shapes, for replays).
  virtual void begin(const BipedWorld& /*world*/) {}
  virtual void record(const TraceRow& row) = 0;
  // Whether rows should carry every body's pose (replays); the CSV trace does not need them.
  [[nodiscard]] virtual bool want_poses() const { return false; }
};

// Called before every world step: lets a robustness study push the biped.
class StepHook {
 public:
  virtual ~StepHook() = default;
  virtual void before_step(int step, BipedWorld& world) = 0;
};

// Several hooks, called in the order added.
class StepHooks final : public StepHook {
 public:
  void add(StepHook* hook) { hooks_.push_back(hook); }
  void before_step(int step, BipedWorld& world) override {
    for (StepHook* hook : hooks_) hook->before_step(step, world);
  }

 private:
  std::vector<StepHook*> hooks_;
};

// Evaluation noise (ModelConfig::evaluation_noise_force): each step a horizontal force on the
// waist, each component uniform in [-force, force], from a splitmix64 sequence.
class WaistNoise final : public StepHook {
 public:
  WaistNoise(double force, std::uint64_t seed);
  void before_step(int step, BipedWorld& world) override;

 private:
  double force_;
  std::uint64_t state_;
};

// A constant horizontal force on the waist for `duration` steps from step `from`.
class WaistPush final : public StepHook {
 public:
  WaistPush(int from, int duration, Vec3 force) : from_(from), until_(from + duration), force_(force) {}
  void before_step(int step, BipedWorld& world) override;

 private:
  int from_, until_;
  Vec3 force_;
};

// Evaluation pushes (ModelConfig::evaluation_push_force): in each interval of `interval` steps a
// WaistPush of random direction and of size uniform in [0, force], starting at a random step of
// the interval's second half, from a splitmix64 sequence.
class WaistPushes final : public StepHook {
 public:
  WaistPushes(double force, int interval, int duration, std::uint64_t seed);
  void before_step(int step, BipedWorld& world) override;

 private:
  double force_;
  int interval_, duration_;
  std::uint64_t state_;
  WaistPush push_{0, 0, {}};
};

// Evaluation friction changes (ModelConfig::evaluation_friction_spread): at step 0 and every
// `interval` steps the ground friction becomes friction_mu x a factor uniform in
// [1 - spread, 1 + spread], from a splitmix64 sequence.
class FrictionChanges final : public StepHook {
 public:
  FrictionChanges(double spread, int interval, std::uint64_t seed);
  void before_step(int step, BipedWorld& world) override;

 private:
  double spread_;
  int interval_;
  std::uint64_t state_;
};

// The noise of one trial of a genome: from its genes' bytes, the trial's index and the round
// (ModelConfig::evaluation_noise_round; 0 leaves it out) only, so the same genome meets the same
// noise on every worker.
[[nodiscard]] std::uint64_t noise_seed(std::span<const double> genes, int trial, int round = 0);
// The pushes' and the friction changes' sequences of a trial: other streams from the same seed.
[[nodiscard]] std::uint64_t push_seed(std::uint64_t noise_seed);
[[nodiscard]] std::uint64_t friction_seed(std::uint64_t noise_seed);

// Beyond the paper, a heuristic (ModelConfig::evaluation_cutoff_factor, docs/MODEL.md): a walk
// stops "hopeless" once its distance so far plus the steps left at `speed_ul_per_step` is at most
// `threshold_ul`. The fitness is then the distance so far, so it is at most the threshold too.
struct Cutoff {
  double threshold_ul = 0;
  double speed_ul_per_step = 0;
};

// What a walk's task fitness is made of, summed over its steps or read at its end.
struct WalkMeasures {
  double distance = 0;     // the paper's (ul)
  int steps = 0;
  double work = 0;         // of the joints (um ul^2/s^2)
  double uprightness = 0;  // the waist's, mean over the steps
  double lateral = 0;      // the fitness point's final lateral offset (ul)
  double clearance = 0;    // the swing feet's, mean over the steps (ul)
};
// The task's fitness (ModelConfig's Task) of a walk.
[[nodiscard]] double task_fitness(const ModelConfig& config, const WalkMeasures& walk);

// Runs `steps` steps of `source` on a fresh world of `model`, with the early stops (and the
// cut-off, if given).
EvaluationResult simulate(const BipedModel& model, CommandSource& source, int steps, TraceSink* trace = nullptr,
                          StepHook* hook = nullptr, const Cutoff* cutoff = nullptr);

// Validates the genes, builds the biped from them and runs the networks (under noise, the mean
// over the noisy trials; docs/MODEL.md), with the gait descriptors if the settings ask for them.
// Throws std::invalid_argument for a bad genome or settings.
EvaluationResult evaluate_genome(std::span<const double> genes, const EvaluationSettings& settings,
                                 TraceSink* trace = nullptr);

}  // namespace bipedevo
