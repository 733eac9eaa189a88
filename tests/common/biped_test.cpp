// The biped as a physical system: standing, stops, early stops, symmetry, determinism, and
// that the body can walk at all under open-loop commands.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/sim/evaluation.h"
#include "tools/open_loop.h"
#include "common/sim/trace_csv.h"

namespace bipedevo {
namespace {

const Morphology kMidMorphology{.lower_leg_radius_ul = 0.1, .lower_leg_mass_um = 0.25, .upper_leg_radius_ul = 0.1,
                                .upper_leg_mass_um = 0.25, .waist_radius_ul = 0.1, .waist_mass_um = 0.25};

// Holds fixed desired angles.
struct FixedCommands final : CommandSource {
  JointTargets targets{};
  JointTargets commands(int, const BipedState&, MotorOutputs& outputs) override {
    outputs = {};
    return targets;
  }
};

struct Recorder final : TraceSink {
  std::vector<TraceRow> rows;
  void record(const TraceRow& row) override { rows.push_back(row); }
};

// Applies a force and torque to the waist from a given step on.
struct WaistPush final : StepHook {
  WaistPush(int from, Vec3 f, Vec3 t = {}) : from_step(from), force(f), torque(t) {}
  int from_step = 0;
  Vec3 force, torque;
  void before_step(int step, BipedWorld& world) override {
    if (step < from_step) return;
    world.push_waist(force);
    world.twist_waist(torque);
  }
};

TEST(Biped, StandsThroughTwoThousandStepsOnNeutralCommands) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace);
  EXPECT_EQ(result.stop, StopReason::kCompleted);
  EXPECT_EQ(result.steps, 2000);
  EXPECT_LT(std::abs(result.fitness), 0.05);
  const BipedState& last = trace.rows.back().state;
  EXPECT_NEAR(last.waist.z, model.waist_height_ul, 0.02);
  EXPECT_LT(std::hypot(last.waist.x, last.waist.y), 0.05);
  EXPECT_TRUE(last.contact[0] && last.contact[1]);
}

TEST(Biped, JointsStayWithinTheirStopsWhenCommandedBeyondThem) {
  ModelConfig config;
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  FixedCommands beyond;
  beyond.targets[0] = {1.0, 1.0, 1.0};     // past every upper stop
  beyond.targets[1] = {-1.0, -1.0, -2.5};  // past every lower stop
  Recorder trace;
  simulate(model, beyond, 400, &trace);
  const double tolerance = 0.05;
  for (const TraceRow& row : trace.rows) {
    for (int side = 0; side < 2; ++side) {
      for (LegJoint joint : kLegJoints) {
        const double angle = row.state.angle_rad[side][static_cast<int>(joint)];
        EXPECT_GE(angle, model.range(joint).min_rad - tolerance) << "step " << row.step;
        EXPECT_LE(angle, model.range(joint).max_rad + tolerance) << "step " << row.step;
      }
    }
  }
}

// A knee bend commanded on a standing biped: how far the knee has gone after `steps`.
double knee_after(const ModelConfig& config, int steps) {
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  FixedCommands bend;
  bend.targets[0][static_cast<int>(LegJoint::kKnee)] = -0.5;
  bend.targets[1][static_cast<int>(LegJoint::kKnee)] = -0.5;
  Recorder trace;
  simulate(model, bend, steps, &trace);
  return trace.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)];
}

TEST(Biped, CompliantMotorWithGainOneOverTheWorldCfmIsTheVelocityMotor) {
  // ODE's motor rows take the world's CFM unless told otherwise: the default actuator is the
  // compliant one with I = 1 / world_cfm.
  ModelConfig same;
  same.actuator = Actuator::kCompliantMotor;
  same.actuator_feedback_gain = 1.0 / same.world_cfm;
  EXPECT_DOUBLE_EQ(knee_after(same, 200), knee_after(ModelConfig{}, 200));
  ModelConfig stiffer = same;
  stiffer.actuator_feedback_gain = 1e9;
  EXPECT_NEAR(knee_after(stiffer, 60), knee_after(ModelConfig{}, 60), 1e-3);
}

TEST(Biped, CompliantMotorWithALowGainTracksMoreSlowly) {
  ModelConfig soft;
  soft.actuator = Actuator::kCompliantMotor;
  soft.actuator_feedback_gain = 10.0;
  const double motor = knee_after(ModelConfig{}, 60), compliant = knee_after(soft, 60);
  EXPECT_LT(motor, -0.1);               // the velocity motor has bent the knee
  EXPECT_GT(compliant, motor + 0.02);    // the compliant one lags behind it
  EXPECT_LT(compliant, -0.005);         // but moves the same way
  // It still stands on neutral commands.
  const BipedModel model = BipedModel::build(soft, kMidMorphology);
  FixedCommands neutral;
  const EvaluationResult result = simulate(model, neutral, 2000, nullptr);
  EXPECT_EQ(result.stop, StopReason::kCompleted);
  EXPECT_LT(std::abs(result.fitness), 0.05);
}

TEST(Biped, ToppledBipedEndsWithFell) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  WaistPush shove(100, {12, 0, 0});  // a steady forward shove tips the straight-legged body over
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &shove);
  EXPECT_LT(trace.rows.back().state.waist.z, model.knee_height_ul);
  EXPECT_EQ(result.stop, StopReason::kFell);
  EXPECT_LT(result.steps, 2000);
}

TEST(Biped, SpunBipedEndsWithTwisted) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  WaistPush spin(20, {}, {0, 0, 150});
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &spin);
  EXPECT_EQ(result.stop, StopReason::kTwisted);
  EXPECT_GT(std::abs(trace.rows.back().state.heading_rad), 0.9);
}

TEST(Biped, LiftedBipedEndsWithRunning) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  WaistPush lift(50, {0, 0, 200});
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &lift);
  EXPECT_EQ(result.stop, StopReason::kRunning);
  // It ends on the third consecutive airborne step, not on the first.
  const auto& rows = trace.rows;
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = rows.size() - 3; i < rows.size(); ++i) {
    EXPECT_FALSE(rows[i].state.contact[0] || rows[i].state.contact[1]);
  }
}

TEST(Biped, BlownUpSimulationIsUnstableNotACrash) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  WaistPush blast(5, {1e9, 0, 1e9});
  const EvaluationResult result = simulate(model, neutral, 2000, nullptr, &blast);
  EXPECT_EQ(result.stop, StopReason::kUnstable);
  EXPECT_EQ(result.fitness, 0.0);
}

// A genome with varied weights whose evaluation survives a few hundred steps.
std::vector<double> test_genome(std::size_t length = 60) {
  std::vector<double> genes(length);
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = round_gene(std::sin(1.7 * static_cast<double>(i) + 0.3) * 0.8);
  return genes;
}

// Mirrored initial commands must give the mirror-image walk for every controller that keeps the
// paper's bilateral symmetry, global sensing with either heading input among them (a heading fed
// to both legs with the same sign would break it).
void expect_mirrored_trajectory(Controller controller, const ModelConfig& config) {
  const GenomeLayout layout = layout_for(controller);
  std::vector<double> genes = test_genome(static_cast<std::size_t>(layout.genes()));
  const int c = layout.initial_commands_offset();
  // Give the left leg a distinct start: knee, roll, pitch = -0.4, 0.6, 0.3; right = 0.9, -0.2, 0.1.
  const std::array<double, 6> start{-0.4, 0.6, 0.3, 0.1, -0.2, 0.9};
  std::copy(start.begin(), start.end(), genes.begin() + c);
  std::vector<double> mirrored = genes;
  std::reverse(mirrored.begin() + c, mirrored.begin() + c + 6);  // the paper's order is symmetric

  Recorder a, b;
  const int steps = 300;
  const EvaluationResult ra = evaluate_genome(genes, {.controller = controller, .steps = steps, .model = config}, &a);
  const EvaluationResult rb = evaluate_genome(mirrored, {.controller = controller, .steps = steps, .model = config}, &b);
  EXPECT_EQ(ra.steps, rb.steps);
  EXPECT_EQ(ra.stop, rb.stop);
  EXPECT_NEAR(ra.fitness, rb.fitness, 1e-6);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double max_lateral = 0, max_heading = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const BipedState& sa = a.rows[i].state;
    const BipedState& sb = b.rows[i].state;
    ASSERT_NEAR(sa.waist.x, sb.waist.x, 1e-6) << "step " << i;
    ASSERT_NEAR(sa.waist.y, -sb.waist.y, 1e-6) << "step " << i;
    ASSERT_NEAR(sa.heading_rad, -sb.heading_rad, 1e-6) << "step " << i;
    ASSERT_NEAR(sa.angle_rad[0][1], sb.angle_rad[1][1], 1e-6) << "step " << i;
    ASSERT_EQ(sa.contact[0], sb.contact[1]) << "step " << i;
    max_lateral = std::max(max_lateral, std::abs(sa.waist.y));
    max_heading = std::max(max_heading, std::abs(sa.heading_rad));
  }
  EXPECT_GT(max_lateral, 1e-3) << "the test genome must move sideways for the mirror to mean something";
  if (controller == Controller::kGlobal) EXPECT_GT(max_heading, 1e-3) << "the heading input must be exercised";
}

TEST(Biped, MirroredInitialCommandsGiveAMirroredTrajectory) {
  expect_mirrored_trajectory(Controller::kDecoupled, ModelConfig{});
}

TEST(Biped, GlobalSensingKeepsTheMirrorSymmetryWithEitherHeadingInput) {
  ModelConfig config;
  expect_mirrored_trajectory(Controller::kGlobal, config);
  config.heading_input = HeadingInput::kMirrored;
  expect_mirrored_trajectory(Controller::kGlobal, config);
  config.global_position_frame = PositionFrame::kBody;
  expect_mirrored_trajectory(Controller::kGlobal, config);
}

// Each global-sensing variant is a different input: the same genome walks differently.
TEST(Biped, HeadingInputAndPositionFrameChangeTheGlobalWalk) {
  const GenomeLayout layout = layout_for(Controller::kGlobal);
  std::vector<double> genes = test_genome(static_cast<std::size_t>(layout.genes()));
  genes[static_cast<std::size_t>(layout.initial_commands_offset()) + 1] = 0.6;  // an asymmetric start
  auto last_lateral = [&](const ModelConfig& config) {
    Recorder r;
    (void)evaluate_genome(genes, {.controller = Controller::kGlobal, .steps = 300, .model = config}, &r);
    return r.rows.at(std::min<std::size_t>(r.rows.size(), 200) - 1).state.waist.y;
  };
  ModelConfig config;
  const double literal = last_lateral(config);
  config.heading_input = HeadingInput::kMirrored;
  EXPECT_NE(last_lateral(config), literal);
  config = ModelConfig{};
  config.global_position_frame = PositionFrame::kBody;
  EXPECT_NE(last_lateral(config), literal);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Biped, SameGenomeTwiceGivesABitIdenticalResultAndTrace) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto first = dir / ("bipedevo-trace-a-" + std::to_string(::getpid()) + ".csv");
  const auto second = dir / ("bipedevo-trace-b-" + std::to_string(::getpid()) + ".csv");
  const std::vector<double> genes = test_genome();
  EvaluationResult ra, rb;
  {
    TraceCsvWriter trace(first);
    ra = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 2000, .model = ModelConfig{}}, &trace);
  }
  {
    TraceCsvWriter trace(second);
    rb = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 2000, .model = ModelConfig{}}, &trace);
  }
  EXPECT_EQ(std::memcmp(&ra.fitness, &rb.fitness, sizeof(double)), 0);
  EXPECT_EQ(ra.steps, rb.steps);
  const std::string a = read_file(first), b = read_file(second);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

// The contralateral controller is the decoupled one plus links: with those links at zero it
// must walk exactly as the decoupled genome does, step for step.
TEST(Biped, ContralateralWithZeroLinksIsExactlyTheDecoupledController) {
  const std::vector<double> genes = test_genome();
  const GenomeLayout d = layout_for(Controller::kDecoupled);
  std::vector<double> contra(genes.begin(), genes.begin() + d.input_weights() + d.recurrent_weights());
  contra.insert(contra.end(), 16, 0.0);
  contra.insert(contra.end(), genes.begin() + d.input_weights() + d.recurrent_weights(), genes.end());
  ASSERT_EQ(static_cast<int>(contra.size()), layout_for(Controller::kContralateral).genes());
  const EvaluationResult a = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 2000, .model = ModelConfig{}});
  const EvaluationResult b = evaluate_genome(contra, {.controller = Controller::kContralateral, .steps = 2000, .model = ModelConfig{}});
  EXPECT_EQ(std::memcmp(&a.fitness, &b.fitness, sizeof(double)), 0);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.stop, b.stop);
  // With links, the same genome moves differently.
  std::fill(contra.begin() + 36, contra.begin() + 52, 0.9);
  const EvaluationResult c = evaluate_genome(contra, {.controller = Controller::kContralateral, .steps = 2000, .model = ModelConfig{}});
  EXPECT_TRUE(c.fitness != a.fitness || c.steps != a.steps);
}

TEST(Biped, MonolithicControllerRunsAndIsDeterministic) {
  std::vector<double> genes(static_cast<std::size_t>(layout_for(Controller::kMonolithic).genes()));
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = round_gene(std::sin(static_cast<double>(i) * 1.7));
  const EvaluationResult a = evaluate_genome(genes, {.controller = Controller::kMonolithic, .steps = 500, .model = ModelConfig{}});
  const EvaluationResult b = evaluate_genome(genes, {.controller = Controller::kMonolithic, .steps = 500, .model = ModelConfig{}});
  EXPECT_GT(a.steps, 50);  // the initial commands alone hold it up for a while
  EXPECT_EQ(std::memcmp(&a.fitness, &b.fitness, sizeof(double)), 0);
  EXPECT_THROW(evaluate_genome(std::vector<double>(60, 0.0), {.controller = Controller::kMonolithic, .steps = 10, .model = ModelConfig{}}),
               std::invalid_argument);
}

TEST(Biped, TraceHasTheDocumentedColumns) {
  const std::string header = TraceCsvWriter::header();
  for (const char* column : {"step,time,waist_sagittal,waist_lateral,waist_height,waist_heading", "left_hip_roll",
                             "left_hip_pitch", "left_knee", "right_knee_vel", "left_contact,right_contact",
                             "left_foot_x", "right_foot_y", "right_hip_pitch_motor"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
}

// Pattern 11 of build/tools/bipedevo-open-loop-search (seed 1, default settings): 6.8 ul, 25
// alternations in 2000 steps. (54 of its 600 patterns walk; the sensitivity to the last digits is
// the chaos of a walking body, so the values are kept exact.)
TEST(Biped, CanWalkOpenLoopWithAlternatingSingleSupport) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  OpenLoopSource walk(OpenLoopPattern{.frequency_hz = 1.5450064628192683,
                                      .roll_amplitude_rad = 0.15962396280124566,
                                      .pitch_amplitude_rad = 0.43044104647497367,
                                      .pitch_phase_rad = -1.5010519960287867,
                                      .knee_rad = -0.230695373516081},
                      model.config.time_step_s);
  ContactCounter contacts;
  const EvaluationResult result = simulate(model, walk, 2000, &contacts);
  EXPECT_EQ(result.stop, StopReason::kCompleted);
  EXPECT_GE(contacts.single_support_alternations, 20);
  EXPECT_GT(result.fitness, 3.0);
}

TEST(Biped, TheLiteralTable1ReadingIsStillAvailable) {
  ModelConfig config;
  config.limb_reading = LimbReading::kTable1;
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  EXPECT_DOUBLE_EQ(model.limb_length_ul, 8.0);
  EXPECT_DOUBLE_EQ(model.waist_height_ul, 16.4);
  FixedCommands neutral;
  EXPECT_EQ(simulate(model, neutral, 200).stop, StopReason::kCompleted);
}

// Evaluation noise: off by default (the paper's evaluation); on, the same genome meets the same
// noise every time, each trial its own, and even a small force changes the walk.
TEST(Biped, EvaluationNoiseIsReproducibleAndEachTrialIsItsOwn) {
  const std::vector<double> genes = test_genome();
  const EvaluationResult plain = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = ModelConfig{}});
  ModelConfig noisy;
  noisy.evaluation_noise_force = 2.0;
  const EvaluationResult one = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = noisy});
  const EvaluationResult again = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = noisy});
  EXPECT_EQ(std::memcmp(&one.fitness, &again.fitness, sizeof(double)), 0);
  EXPECT_EQ(one.steps, again.steps);
  EXPECT_NE(one.fitness, plain.fitness);

  // Two trials: the mean of trial 0 (the one-trial result) and another, different walk.
  noisy.evaluation_noise_trials = 2;
  const EvaluationResult two = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = noisy});
  EXPECT_NE(two.fitness, one.fitness);
  EXPECT_NE(noise_seed(genes, 0), noise_seed(genes, 1));
  std::vector<double> other = genes;
  other[0] = round_gene(other[0] == 1.0 ? 0.99 : other[0] + 0.01);
  EXPECT_NE(noise_seed(genes, 0), noise_seed(other, 0));
  // A gene of -0.0 is the gene 0.0 (the fitness cache takes them as one genome): the same noise.
  std::vector<double> zero = genes, negative_zero = genes;
  zero[3] = 0.0;
  negative_zero[3] = round_gene(-0.004);
  ASSERT_TRUE(std::signbit(negative_zero[3]));
  EXPECT_EQ(noise_seed(zero, 0), noise_seed(negative_zero, 0));

  // The trace of a noisy evaluation is trial 0's walk.
  Recorder trace;
  noisy.evaluation_noise_trials = 1;
  const EvaluationResult traced = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = noisy}, &trace);
  EXPECT_EQ(static_cast<int>(trace.rows.size()), traced.steps);
  EXPECT_EQ(traced.fitness, one.fitness);
}

// The noise pushes the waist sideways and forwards, within [-force, force], with mean about 0.
TEST(Biped, WaistNoiseStaysWithinItsForceAndAveragesOut) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  BipedWorld world(model);
  WaistNoise noise(3.0, 12345);
  double sum = 0, largest = 0;
  const int steps = 4000;
  for (int step = 0; step < steps; ++step) {
    noise.before_step(step, world);
    const Vec3 force = world.waist_force();
    EXPECT_EQ(force.z, 0.0);
    largest = std::max({largest, std::abs(force.x), std::abs(force.y)});
    sum += force.x + force.y;
    world.step();
  }
  EXPECT_LE(largest, 3.0);
  EXPECT_GT(largest, 2.9);
  EXPECT_LT(std::abs(sum / (2 * steps)), 0.1);
}

}  // namespace
}  // namespace bipedevo
