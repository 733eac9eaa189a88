// The task (ModelConfig's Task): the terrains a walk stands on, the switchable early stops, the
// fitness measures and terms, and the refusals of a wrong task.
#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "common/sim/evaluation.h"
#include "tests/common/sim/sim_test_support.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using namespace testing_support;
using ::testing::HasSubstr;

// The biped on neutral commands for `steps` steps: its last state.
BipedState stand(const ModelConfig& config, int steps, EvaluationResult* result = nullptr) {
  FixedCommands neutral;
  Recorder trace;
  const EvaluationResult r = simulate(BipedModel::build(config, kMidMorphology), neutral, steps, &trace);
  if (result != nullptr) *result = r;
  return trace.rows.back().state;
}

// A biped whose feet start over the first step is pushed out onto it and stands there: the step's
// box is ground, and the clearance and the waist's height are measured from the step's top.
TEST(Task, TheBipedStandsOnAStepAndItsClearanceIsFromTheStepsTop) {
  ModelConfig config;
  config.terrain = Terrain::kSteps;
  config.terrain_first_ul = -1.0;
  config.step_height_ul = 0.05;
  config.step_length_ul = 2.0;
  config.stop_running = false;  // the push out of the box is a hop
  EvaluationResult result;
  const BipedState last = stand(config, 1500, &result);
  EXPECT_EQ(result.stop, StopReason::kCompleted);
  EXPECT_TRUE(last.contact[0] && last.contact[1]);
  for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(last.foot_clearance[leg], 0.0, 2 * config.contact_surface_layer_ul);
  EXPECT_NEAR(last.waist.z - stand(ModelConfig{}, 1500).waist.z, 0.05, 0.01);
}

// On bumps under its feet the biped settles onto the height grid (ODE's heightfield, turned so
// its heights are the world's z), not onto the plane beneath: each foot's lowest point ends on
// the surface Ground::height gives, well above the plane.
TEST(Task, TheBipedSettlesOntoTheBumpsWhereTheirHeightSays) {
  ModelConfig config;
  config.terrain = Terrain::kBumps;
  config.terrain_first_ul = -3.0;
  config.bump_height_ul = 0.1;
  config.bump_wavelength_ul = 2.0;
  config.stop_running = false;
  config.stop_fell = false;
  const BipedState last = stand(config, 1500);
  ASSERT_TRUE(last.contact[0] || last.contact[1]);
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  const BipedWorld world(model);
  for (int leg = 0; leg < 2; ++leg) {
    if (!last.contact[leg]) continue;
    // The grid's triangles lie within a few thousandths of the smooth surface at this resolution.
    EXPECT_NEAR(last.foot_clearance[leg], 0.0, 0.015) << "leg " << leg;
    EXPECT_GT(world.ground().height(last.foot[leg].x, last.foot[leg].y), 0.01) << "leg " << leg;
  }
  // The bumps are the seed's: another seed, another ground.
  ModelConfig other = config;
  other.bump_seed = 2;
  const BipedWorld second(BipedModel::build(other, kMidMorphology));
  EXPECT_NE(world.ground().height(0.3, 0.1), second.ground().height(0.3, 0.1));
}

// A slope tilts gravity: a biped standing on neutral commands on a 10 degree slope uphill is
// pulled back down it, and one on -10 degrees forward.
TEST(Task, ASlopeTiltsGravityAndPullsAStandingBipedDownhill) {
  ModelConfig up;
  up.terrain = Terrain::kSlope;
  up.slope_deg = 10;
  up.stop_fell = false;
  ModelConfig down = up;
  down.slope_deg = -10;
  const BipedWorld world(BipedModel::build(up, kMidMorphology));
  const Vec3 g = world.ground().gravity(9.8);
  EXPECT_NEAR(g.x, -9.8 * std::sin(10 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(g.z, -9.8 * std::cos(10 * std::numbers::pi / 180), 1e-12);
  const double flat = stand(ModelConfig{}, 500).centre_of_mass.x;
  EXPECT_LT(stand(up, 500).centre_of_mass.x, flat - 1e-3);
  EXPECT_GT(stand(down, 500).centre_of_mass.x, flat + 1e-3);
}

// Each early stop can be switched off: a biped pushed over falls at the default, and with the
// fall stop off it lies there until the last step.
TEST(Task, AnEarlyStopSwitchedOffLetsTheWalkRunOut) {
  struct Topple : StepHook {
    void before_step(int step, BipedWorld& world) override {
      if (step < 100) world.push_waist({40, 0, 0});
    }
  };
  const auto run = [](const ModelConfig& config) {
    FixedCommands neutral;
    Topple topple;
    return simulate(BipedModel::build(config, kMidMorphology), neutral, 1500, nullptr, &topple);
  };
  ModelConfig config;
  config.stop_running = false;
  config.stop_twisted = false;
  EXPECT_EQ(run(config).stop, StopReason::kFell);
  config.stop_fell = false;
  const EvaluationResult lying = run(config);
  EXPECT_EQ(lying.stop, StopReason::kCompleted);
  EXPECT_EQ(lying.steps, 1500);
}

// The fitness measures of one walk: speed is the distance over the time walked, to the bit; the
// distance per energy divides it by the joints' work, and asking for it (the joints' feedback)
// leaves the motion exactly as it was; the weighted terms add what they say.
TEST(Task, TheFitnessMeasuresAreTheDistanceOverTimeOrWork) {
  const GenomeLayout layout = layout_for(Controller::kDecoupled);
  const std::vector<double> genes = test_genome(static_cast<std::size_t>(layout.genes()));
  const auto walk = [&](const ModelConfig& config, Recorder* trace = nullptr) {
    return evaluate_genome(genes, {.controller = Controller::kDecoupled, .steps = 600, .model = config}, trace);
  };
  Recorder plain_trace, energy_trace;
  const EvaluationResult plain = walk(ModelConfig{}, &plain_trace);
  ModelConfig speed;
  speed.fitness = FitnessMeasure::kSpeed;
  const EvaluationResult fast = walk(speed);
  EXPECT_EQ(fast.fitness, plain.fitness / (plain.steps * speed.time_step_s));

  ModelConfig energy;
  energy.fitness = FitnessMeasure::kDistancePerEnergy;
  const EvaluationResult efficient = walk(energy, &energy_trace);
  ASSERT_EQ(plain_trace.rows.size(), energy_trace.rows.size());
  EXPECT_EQ(plain_trace.rows.back().state.centre_of_mass, energy_trace.rows.back().state.centre_of_mass);
  const double work = plain.fitness / efficient.fitness;
  // The joints did work: at least the 600 steps' worth of holding a leg up against gravity is not
  // needed, but the motors moved the legs, so more than nothing and less than every motor at its
  // ceiling at 1 rad/s all the time.
  EXPECT_GT(work, 1e-3);
  EXPECT_LT(work, 6 * ModelConfig{}.torque_max * 600 * ModelConfig{}.time_step_s);

  ModelConfig upright;
  upright.fitness_uprightness_weight = 2;
  const double bonus = walk(upright).fitness - plain.fitness;
  EXPECT_GT(bonus, 0);
  EXPECT_LE(bonus, 2 + 1e-12);
  ModelConfig straight;
  straight.fitness_straightness_weight = 1;
  const double lateral = plain_trace.rows.back().state.centre_of_mass.y - plain_trace.rows.front().state.centre_of_mass.y;
  EXPECT_NEAR(walk(straight).fitness, plain.fitness - std::abs(lateral), 0.05);

  // The swing feet's clearance, from the trace: each step's mean height of the feet off the ground.
  double swing = 0;
  int lifted = 0;
  for (const auto& row : plain_trace.rows) {
    double sum = 0;
    int off = 0;
    for (int i = 0; i < row.state.legs; ++i) {
      if (row.state.contact[i]) continue;
      sum += std::max(0.0, row.state.foot_clearance[i]);
      ++off;
    }
    if (off > 0) ++lifted;
    swing += off > 0 ? sum / off : 0.0;
  }
  ASSERT_GT(lifted, 0);  // the walk lifts a foot
  ModelConfig clear;
  clear.fitness_clearance_weight = 10;
  EXPECT_NEAR(walk(clear).fitness - plain.fitness, 10 * swing / static_cast<double>(plain.steps), 1e-9);
  EXPECT_GT(walk(clear).fitness, plain.fitness);
}

// A wrong task is refused naming its key.
TEST(Task, AWrongTaskIsRefusedNamingItsKey) {
  const auto refusal = [](const nlohmann::json& settings) {
    return error_of([&] { settings.get<ModelConfig>().validate(); });
  };
  EXPECT_THAT(error_of([] { nlohmann::json{{"fitness", "height"}}.get<ModelConfig>(); }),
              HasSubstr("fitness must be distance or speed or distance_per_energy, got \"height\""));
  EXPECT_THAT(error_of([] { nlohmann::json{{"terrain", "ice"}}.get<ModelConfig>(); }), HasSubstr("terrain must be flat or"));
  EXPECT_THAT(refusal({{"terrain", "bars"}, {"bar_height_ul", -0.01}}), HasSubstr("bar_height_ul must be in [0, 10]"));
  EXPECT_THAT(refusal({{"terrain", "bars"}}), HasSubstr("bar_height_ul must be above 0 with terrain bars"));
  EXPECT_THAT(refusal({{"bar_height_ul", 0.01}}), HasSubstr("bar_height_ul is set, but it belongs to terrain bars"));
  EXPECT_THAT(refusal({{"slope_deg", 5.0}}), HasSubstr("slope_deg is set, but it belongs to terrain slope"));
  EXPECT_THAT(refusal({{"terrain", "slope"}, {"slope_deg", 5.0}, {"step_count", 3}}),
              HasSubstr("step_count is set, but it belongs to terrain steps and terrain is slope"));
  EXPECT_THAT(refusal({{"bump_seed", 7}}), HasSubstr("bump_seed is set, but it belongs to terrain bumps"));
  EXPECT_THAT(refusal({{"bar_spacing_ul", 2.0}}), HasSubstr("bar_spacing_ul is set, but it belongs to terrain bars"));
  EXPECT_THAT(refusal({{"terrain_first_ul", 1.0}}), HasSubstr("terrain_first_ul is set, but it belongs to terrains bumps and steps"));
  EXPECT_THAT(refusal({{"terrain", "slope"}, {"slope_deg", 40.0}, {"friction_mu", 0.5}}),
              HasSubstr("slope_deg 40 is steeper than the feet can stand on"));
  EXPECT_THAT(refusal({{"terrain", "slope"}, {"slope_deg", 60.0}}), HasSubstr("slope_deg must be in [-45, 45]"));
  EXPECT_THAT(refusal({{"fitness", "speed"}, {"evaluation_cutoff_factor", 1.5}}),
              HasSubstr("cannot be used with the cut-off"));
  EXPECT_THAT(refusal({{"stop_fell", 1}}), HasSubstr("stop_fell must be true or false"));
  EXPECT_NO_THROW(nlohmann::json({{"terrain", "slope"}, {"slope_deg", 5.0}}).get<ModelConfig>().validate());
}

}  // namespace
}  // namespace bipedevo
