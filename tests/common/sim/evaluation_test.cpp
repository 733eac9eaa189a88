// The evaluation of a genome: symmetry, determinism, the controllers, the trace, evaluation noise.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ode/ode.h>

#include "common/sim/evaluation.h"
#include "common/sim/trace_csv.h"
#include "tests/error_of.h"
#include "tests/common/sim/sim_test_support.h"

namespace bipedevo {
namespace {

using namespace testing_support;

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
  // The Matsuoka kind's legs are decoupled and identical too (controllers.h).
  expect_mirrored_trajectory(controller_from_string("matsuoka"), ModelConfig{});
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

// QuickStep draws from ODE's one global random generator: an evaluation must not depend on what
// else used it before, nor on evaluations running at the same time on other threads.
TEST(Biped, QuickStepEvaluationsDoNotDependOnOtherWorlds) {
  ModelConfig model;
  model.solver = Solver::kQuickStep;
  const EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 1500, .model = model};
  const std::vector<double> genes = test_genome();
  const EvaluationResult alone = evaluate_genome(genes, settings);
  dRandSetSeed(12345);  // someone else's use of the generator
  const EvaluationResult after = evaluate_genome(genes, settings);
  EXPECT_EQ(std::memcmp(&alone.fitness, &after.fitness, sizeof(double)), 0);
  std::vector<EvaluationResult> parallel(4);
  {
    std::vector<std::jthread> threads;
    for (auto& result : parallel) threads.emplace_back([&] { result = evaluate_genome(genes, settings); });
  }
  for (const EvaluationResult& r : parallel) {
    EXPECT_EQ(std::memcmp(&alone.fitness, &r.fitness, sizeof(double)), 0);
    EXPECT_EQ(alone.steps, r.steps);
  }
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
                             "left_foot_x", "right_foot_y", "right_hip_pitch_motor",
                             "left_foot_clearance,right_foot_clearance"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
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
  // A round is other noise for the same genome; round 0 is the genes alone.
  EXPECT_NE(noise_seed(genes, 0, 1), noise_seed(genes, 0));
  EXPECT_NE(noise_seed(genes, 0, 1), noise_seed(genes, 0, 2));
  ModelConfig round = noisy;
  round.evaluation_noise_round = 1;
  EXPECT_NE(evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = round}).fitness, two.fitness);

  // The trace of a noisy evaluation is trial 0's walk.
  Recorder trace;
  noisy.evaluation_noise_trials = 1;
  const EvaluationResult traced = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = noisy}, &trace);
  EXPECT_EQ(static_cast<int>(trace.rows.size()), traced.steps);
  EXPECT_EQ(traced.fitness, one.fitness);
}

// The cut-off (a heuristic, docs/MODEL.md): a walk stops "hopeless" at the first step where its
// distance so far plus the steps left at the cut-off speed is at most the threshold, with the
// distance so far as its fitness; a threshold never reached changes nothing, bit for bit.
TEST(Biped, TheCutOffEndsAWalkAtTheFirstStepItCanNoLongerPassTheThreshold) {
  const std::vector<double> genes = test_genome();
  const int steps = 600;
  Recorder trace;
  const EvaluationResult plain =
      evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = ModelConfig{}}, &trace);
  ASSERT_GT(plain.steps, 100) << "the test genome must walk a while for a cut to mean something";
  const double start = trace.rows.back().state.centre_of_mass.x - plain.fitness;

  ModelConfig cut;
  cut.evaluation_cutoff_threshold_ul = -1e9;
  cut.evaluation_cutoff_speed_ul_per_step = 1;
  const EvaluationResult never = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = cut});
  EXPECT_EQ(std::memcmp(&never.fitness, &plain.fitness, sizeof(double)), 0);
  EXPECT_EQ(never.steps, plain.steps);
  EXPECT_EQ(never.stop, plain.stop);

  // A threshold above the walk's own fitness at a speed it cannot keep up: cut where the trace says.
  cut.evaluation_cutoff_threshold_ul = plain.fitness + 0.05;
  cut.evaluation_cutoff_speed_ul_per_step = 0.2 / steps;
  int expected = plain.steps;
  for (const TraceRow& row : trace.rows) {
    const int done = row.step + 1;
    if (done < steps && row.state.centre_of_mass.x - start + (steps - done) * cut.evaluation_cutoff_speed_ul_per_step <=
                            cut.evaluation_cutoff_threshold_ul) {
      expected = done;
      break;
    }
  }
  ASSERT_LT(expected, plain.steps);
  const EvaluationResult hopeless = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = cut});
  EXPECT_EQ(hopeless.stop, StopReason::kHopeless);
  EXPECT_EQ(hopeless.steps, expected);
  EXPECT_EQ(hopeless.fitness, trace.rows[static_cast<std::size_t>(expected - 1)].state.centre_of_mass.x - start);
  EXPECT_LE(hopeless.fitness, cut.evaluation_cutoff_threshold_ul);
  EXPECT_EQ(to_string(StopReason::kHopeless), "hopeless");
  EXPECT_EQ(stop_reason_from_string("hopeless"), StopReason::kHopeless);

  // Under noise the threshold is the mean's: the trials left count at the cut-off speed, and a
  // cut trial ends the evaluation with its fitness at most the threshold.
  ModelConfig noisy;
  noisy.evaluation_noise_force = 2.0;
  noisy.evaluation_noise_trials = 3;
  const EvaluationResult mean = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = noisy});
  noisy.evaluation_cutoff_threshold_ul = -1e9;
  noisy.evaluation_cutoff_speed_ul_per_step = 1;
  const EvaluationResult uncut = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = noisy});
  EXPECT_EQ(std::memcmp(&uncut.fitness, &mean.fitness, sizeof(double)), 0);
  EXPECT_EQ(uncut.steps, mean.steps);
  noisy.evaluation_cutoff_threshold_ul = mean.fitness + 0.05;
  noisy.evaluation_cutoff_speed_ul_per_step = 0.2 / steps;
  const EvaluationResult noisy_cut = evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = steps, .model = noisy});
  EXPECT_EQ(noisy_cut.stop, StopReason::kHopeless);
  EXPECT_LE(noisy_cut.fitness, noisy.evaluation_cutoff_threshold_ul);
}

// Evaluation pushes: off by default; on, a push lands in each interval's second half only (an
// evaluation shorter than half an interval is the noiseless one, bit for bit), the same genome
// meets the same pushes every time, and pushes alone make the evaluation noisy (its trials count).
TEST(Biped, EvaluationPushesLandInEachIntervalsSecondHalfAndAreReproducible) {
  const std::vector<double> genes = test_genome();
  const auto evaluate = [&](const ModelConfig& model) {
    return evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = model});
  };
  const EvaluationResult plain = evaluate(ModelConfig{});
  EXPECT_FALSE(ModelConfig{}.noisy_evaluation());
  ModelConfig pushed;
  pushed.evaluation_push_force = 40.0;
  pushed.evaluation_push_interval_steps = 1000;
  EXPECT_TRUE(pushed.noisy_evaluation());
  const EvaluationResult early = evaluate(pushed);
  EXPECT_EQ(std::memcmp(&early.fitness, &plain.fitness, sizeof(double)), 0);
  EXPECT_EQ(early.steps, plain.steps);

  pushed.evaluation_push_interval_steps = 100;
  const EvaluationResult one = evaluate(pushed), again = evaluate(pushed);
  EXPECT_EQ(std::memcmp(&one.fitness, &again.fitness, sizeof(double)), 0);
  EXPECT_NE(one.fitness, plain.fitness);
  pushed.evaluation_noise_trials = 2;
  EXPECT_NE(evaluate(pushed).fitness, one.fitness);

  // A clean first trial: the mean of the noiseless walk and trial 1's pushed one.
  ModelConfig mixed = pushed;
  mixed.evaluation_clean_trials = 1;
  const EvaluationResult with_clean = evaluate(mixed);
  EXPECT_NE(with_clean.fitness, evaluate(pushed).fitness);
  EXPECT_NE(with_clean.fitness, plain.fitness);
  mixed.evaluation_clean_trials = 2;
  EXPECT_THAT(testing_support::error_of([&] { (void)evaluate(mixed); }),
              ::testing::HasSubstr("evaluation_clean_trials (2) must be below evaluation_noise_trials (2)"));

  // Pushes and waist noise together differ from either alone.
  pushed.evaluation_noise_trials = 1;
  ModelConfig both = pushed, noise_only;
  both.evaluation_noise_force = noise_only.evaluation_noise_force = 2.0;
  EXPECT_NE(evaluate(both).fitness, one.fitness);
  EXPECT_NE(evaluate(both).fitness, evaluate(noise_only).fitness);
}

// Evaluation friction changes: a new friction at step 0 and each interval's first step only,
// within friction_mu x [1 - spread, 1 + spread]; the same genome meets the same frictions every
// time, and they alone make the evaluation noisy and change the walk.
TEST(Biped, EvaluationFrictionChangesStayInTheirSpreadAndAreReproducible) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  BipedWorld world(model);
  EXPECT_EQ(world.friction_scale(), 1.0);
  FrictionChanges changes(0.5, 100, 777);
  std::vector<double> drawn;
  double previous = world.friction_scale();
  for (int step = 0; step < 1000; ++step) {
    changes.before_step(step, world);
    if (step % 100 != 0) {
      EXPECT_EQ(world.friction_scale(), previous) << "step " << step;
    } else {
      drawn.push_back(world.friction_scale());
    }
    previous = world.friction_scale();
  }
  ASSERT_EQ(drawn.size(), 10U);
  for (double scale : drawn) {
    EXPECT_GE(scale, 0.5);
    EXPECT_LE(scale, 1.5);
  }
  EXPECT_GT(*std::max_element(drawn.begin(), drawn.end()) - *std::min_element(drawn.begin(), drawn.end()), 0.3);

  const std::vector<double> genes = test_genome();
  const auto evaluate = [&](const ModelConfig& settings) {
    return evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 400, .model = settings});
  };
  const EvaluationResult plain = evaluate(ModelConfig{});
  ModelConfig changed;
  changed.evaluation_friction_spread = 0.5;
  changed.evaluation_friction_interval_steps = 100;
  EXPECT_TRUE(changed.noisy_evaluation());
  const EvaluationResult one = evaluate(changed), again = evaluate(changed);
  EXPECT_EQ(std::memcmp(&one.fitness, &again.fitness, sizeof(double)), 0);
  EXPECT_NE(one.fitness, plain.fitness);
  ModelConfig pushed = changed;
  pushed.evaluation_push_force = 40.0;
  pushed.evaluation_push_interval_steps = 100;
  EXPECT_NE(evaluate(pushed).fitness, one.fitness);
  // A clean first trial of two: the mean still meets the second trial's friction changes.
  changed.evaluation_noise_trials = 2;
  changed.evaluation_clean_trials = 1;
  EXPECT_NE(evaluate(changed).fitness, plain.fitness);
  changed.evaluation_noise_trials = 1;
  changed.evaluation_clean_trials = 0;
  changed.evaluation_friction_spread = 2.0;
  EXPECT_THAT(testing_support::error_of([&] { (void)evaluate(changed); }),
              ::testing::HasSubstr("evaluation_friction_spread"));
}

// Under the worst-walk fitness a noisy evaluation counts its shortest walk, where the mean counts
// them all: the same walks, only their sum replaced by their least.
TEST(Biped, TheWorstWalkFitnessIsTheShortestOfTheNoisyWalks) {
  const std::vector<double> genes = test_genome();
  const auto evaluate = [&](const ModelConfig& settings) {
    return evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 600, .model = settings});
  };
  ModelConfig pushed;
  pushed.evaluation_push_force = 80.0;
  pushed.evaluation_push_interval_steps = 100;
  const EvaluationResult first = evaluate(pushed);  // one walk: trial 0 of any larger evaluation
  ModelConfig worst = pushed;
  worst.evaluation_trials_fitness = TrialsFitness::kWorst;
  const EvaluationResult worst1 = evaluate(worst);
  EXPECT_EQ(std::memcmp(&first.fitness, &worst1.fitness, sizeof(double)), 0);
  pushed.evaluation_noise_trials = worst.evaluation_noise_trials = 2;
  const EvaluationResult mean2 = evaluate(pushed), worst2 = evaluate(worst);
  const double second = 2 * mean2.fitness - first.fitness;  // trial 1's distance
  ASSERT_GT(std::abs(second - first.fitness), 1e-6) << "the two walks should differ";
  EXPECT_NEAR(worst2.fitness, std::min(first.fitness, second), 1e-9);
  EXPECT_LT(worst2.fitness, mean2.fitness);
  EXPECT_EQ(worst2.steps, mean2.steps);  // steps and stop: the shortest walk's under either
  EXPECT_EQ(worst2.stop, mean2.stop);
  EXPECT_EQ(to_string(TrialsFitness::kWorst), "worst");
  EXPECT_NE(settings_fingerprint(worst), settings_fingerprint(pushed));
  worst.evaluation_cutoff_speed_ul_per_step = 0.01;
  EXPECT_THAT(testing_support::error_of([&] { (void)evaluate(worst); }),
              ::testing::HasSubstr("evaluation_trials_fitness"));
  TrialsFitness parsed{};
  EXPECT_THAT(testing_support::error_of([&] { from_string("least", parsed); }),
              ::testing::HasSubstr("mean or worst"));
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

TEST(EvaluationSettings, APeersSettingsAreValidatedAndNamed) {
  const EvaluationSettings s = evaluation_settings("global", 1200, parse_model_json(R"({"friction_mu": 0.5})"));
  EXPECT_EQ(s.controller, Controller::kGlobal);
  EXPECT_EQ(s.steps, 1200);
  EXPECT_EQ(s.model.friction_mu, 0.5);
  EXPECT_EQ(parse_model_json("").time_step_s, ModelConfig{}.time_step_s);  // empty: the defaults
  const auto why = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(why([] { (void)evaluation_settings("quadruped", 10, {}); }).find("quadruped"), std::string::npos);
  EXPECT_NE(why([] { (void)evaluation_settings("decoupled", 0, {}); }).find("steps must be in"), std::string::npos);
  EXPECT_NE(why([] { (void)parse_model_json(R"({"frction_mu": 1})"); }).find("unknown model setting \"frction_mu\""),
            std::string::npos);
  EXPECT_NE(why([] { (void)parse_model_json("[1, 2]"); }).find("JSON object"), std::string::npos);
  EXPECT_NE(why([] { (void)parse_model_json("{"); }).find("not valid JSON"), std::string::npos);
  EXPECT_NE(why([] { (void)parse_model_json(R"({"friction_mu": -1})"); }).find("friction_mu"), std::string::npos);
}

}  // namespace
}  // namespace bipedevo
