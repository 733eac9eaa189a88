// The biped as a physical system: standing, stops, actuators, early stops.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/sim/evaluation.h"
#include "tests/common/sim/sim_test_support.h"

namespace bipedevo {
namespace {

using namespace testing_support;

double knee_after(const ModelConfig& config, int steps) {
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  FixedCommands bend;
  bend.targets[0][static_cast<int>(LegJoint::kKnee)] = -0.5;
  bend.targets[1][static_cast<int>(LegJoint::kKnee)] = -0.5;
  Recorder trace;
  simulate(model, bend, steps, &trace);
  return trace.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)];
}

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
  // Standing, each foot's lowest point is on the ground: ODE lets it sink by about the contact's surface layer.
  for (double clearance : last.foot_clearance) EXPECT_NEAR(clearance, 0.0, 2 * ModelConfig{}.contact_surface_layer_ul);
}

// The screen's levels (docs/studies/preregistration-screen.md) must leave a biped that stands: on
// neutral commands for 2000 steps at every time step and the lowest torque ceiling, and holding a
// bent knee under load at that ceiling, where a quarter of it cannot.
TEST(Biped, StandsAndHoldsABentKneeAtTheScreensLevels) {
  for (const double dt : {0.004, 0.006, 0.008, 0.01}) {
    ModelConfig config;
    config.time_step_s = dt;
    config.torque_max = 20;
    FixedCommands neutral;
    const EvaluationResult result = simulate(BipedModel::build(config, kMidMorphology), neutral, 2000);
    EXPECT_EQ(result.stop, StopReason::kCompleted) << "time step " << dt;
  }
  const auto knee_held = [](double torque) {
    ModelConfig config;
    config.torque_max = torque;
    FixedCommands bent;
    for (auto& leg : bent.targets) leg[static_cast<int>(LegJoint::kKnee)] = -0.3;
    Recorder trace;
    simulate(BipedModel::build(config, kMidMorphology), bent, 400, &trace);
    return trace.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)];
  };
  EXPECT_NEAR(knee_held(20), -0.3, 0.01);
  EXPECT_LT(knee_held(5), -0.6);
}

// Bars across the path are ground: a biped whose feet start inside one is pushed out onto it (a
// hop, so the running stop is off here) and stands there in contact, its feet a bar's height above
// the plane; bars ahead of it leave a standing biped as on the flat plane.
TEST(Biped, StandsOnABarUnderItsFeetAndAsOnTheFlatBesideBarsAhead) {
  ModelConfig config;
  config.airborne_steps_limit = 100000;
  config.terrain = Terrain::kBars;
  config.bar_height_ul = 0.05;
  config.bar_first_ul = -0.5;
  config.bar_depth_ul = 1.0;
  config.bar_count = 1;
  FixedCommands neutral;
  Recorder on_bar;
  EXPECT_EQ(simulate(BipedModel::build(config, kMidMorphology), neutral, 2000, &on_bar).stop, StopReason::kCompleted);
  const BipedState& last = on_bar.rows.back().state;
  EXPECT_TRUE(last.contact[0] && last.contact[1]);
  for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(last.foot_clearance[leg], 0.05, 2 * config.contact_surface_layer_ul);

  config = ModelConfig{};
  config.terrain = Terrain::kBars;
  config.bar_height_ul = 0.05;
  Recorder ahead, flat;
  simulate(BipedModel::build(config, kMidMorphology), neutral, 500, &ahead);
  simulate(BipedModel::build(ModelConfig{}, kMidMorphology), neutral, 500, &flat);
  EXPECT_EQ(ahead.rows.back().state.waist.z, flat.rows.back().state.waist.z);
}

// The knee's commanded range reaches knee_command_overshoot_rad past the straight stop, so a
// saturated output presses the knee onto it; at 0 (the default) it is the joint's range exactly.
TEST(Biped, KneeCommandOvershootExtendsOnlyTheKneesCommandedRangePastItsStop) {
  ModelConfig config;
  const BipedModel plain = BipedModel::build(config, kMidMorphology);
  EXPECT_EQ(plain.command_range(LegJoint::kKnee), plain.range(LegJoint::kKnee));
  config.knee_command_overshoot_rad = 0.1;
  const BipedModel locked = BipedModel::build(config, kMidMorphology);
  EXPECT_DOUBLE_EQ(locked.command_range(LegJoint::kKnee).max_rad, config.knee_max_rad + 0.1);
  EXPECT_DOUBLE_EQ(locked.command_range(LegJoint::kKnee).min_rad, config.knee_min_rad);
  EXPECT_EQ(locked.command_range(LegJoint::kHipPitch), locked.range(LegJoint::kHipPitch));
  EXPECT_EQ(locked.range(LegJoint::kKnee), plain.range(LegJoint::kKnee));  // the stops stay where they are
}

// The paper's simulator's defaults (docs/MODEL.md): every row's CFM epsilon x h / mass scale, ERP
// gamma; the settings they replace are refused beside them, naming the setting.
TEST(Biped, MathEngineConstraintDefaultsMapEpsilonAndGammaAndStillStand) {
  ModelConfig config;
  config.constraint_defaults = ConstraintDefaults::kMathEngine;
  const ConstraintSoftness soft = constraint_softness(config);
  EXPECT_DOUBLE_EQ(soft.world_cfm, 0.01 * config.time_step_s);
  EXPECT_DOUBLE_EQ(soft.contact_cfm, soft.world_cfm);
  EXPECT_DOUBLE_EQ(soft.world_erp, 0.2);
  EXPECT_DOUBLE_EQ(soft.contact_erp, 0.2);
  const ConstraintSoftness plain = constraint_softness(ModelConfig{});
  EXPECT_DOUBLE_EQ(plain.world_cfm, ModelConfig{}.world_cfm);
  EXPECT_DOUBLE_EQ(plain.contact_cfm, ModelConfig{}.contact_soft_cfm);

  const BipedModel model = BipedModel::build(config, kMidMorphology);
  FixedCommands neutral;
  EXPECT_EQ(simulate(model, neutral, 2000).stop, StopReason::kCompleted);

  config.world_cfm = 1e-3;
  try {
    config.validate();
    FAIL() << "world_cfm with constraint_defaults mathengine was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("world_cfm"), std::string::npos) << error.what();
  }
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
  SteadyWaistPush shove(100, {12, 0, 0});  // a steady forward shove tips the straight-legged body over
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &shove);
  EXPECT_LT(trace.rows.back().state.waist.z, model.knee_height_ul);
  EXPECT_EQ(result.stop, StopReason::kFell);
  EXPECT_LT(result.steps, 2000);
}

TEST(Biped, SpunBipedEndsWithTwisted) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  SteadyWaistPush spin(20, {}, {0, 0, 150});
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &spin);
  EXPECT_EQ(result.stop, StopReason::kTwisted);
  EXPECT_GT(std::abs(trace.rows.back().state.heading_rad), 0.9);
}

TEST(Biped, LiftedBipedEndsWithRunning) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  SteadyWaistPush lift(50, {0, 0, 200});
  Recorder trace;
  const EvaluationResult result = simulate(model, neutral, 2000, &trace, &lift);
  EXPECT_EQ(result.stop, StopReason::kRunning);
  // It ends on the third consecutive airborne step, not on the first.
  const auto& rows = trace.rows;
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = rows.size() - 3; i < rows.size(); ++i) {
    EXPECT_FALSE(rows[i].state.contact[0] || rows[i].state.contact[1]);
  }
  // Lifted, the feet clear the ground: their lowest points rise with the waist.
  const BipedState& first = rows.front().state;
  const BipedState& last = rows.back().state;
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(last.foot_clearance[i], first.foot_clearance[i] + 0.5 * (last.waist.z - first.waist.z));
  }
}

TEST(Biped, BlownUpSimulationIsUnstableNotACrash) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  FixedCommands neutral;
  SteadyWaistPush blast(5, {1e9, 0, 1e9});
  const EvaluationResult result = simulate(model, neutral, 2000, nullptr, &blast);
  EXPECT_EQ(result.stop, StopReason::kUnstable);
  EXPECT_EQ(result.fitness, 0.0);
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

}  // namespace
}  // namespace bipedevo

namespace bipedevo {
namespace {

using namespace testing_support;

// How far the standing biped's waist slides in `steps` under a steady sideways push.
double slide_under_push(const ModelConfig& config, int steps, double force) {
  const BipedModel model = BipedModel::build(config, kMidMorphology);
  FixedCommands neutral;
  SteadyWaistPush push(0, {0, force, 0});
  Recorder trace;
  simulate(model, neutral, steps, &trace, &push);
  return std::abs(trace.rows.back().state.waist.y);
}

TEST(Biped, PyramidFrictionBoundsTheForceNotTheCoefficient) {
  // A push of 10 um ul/s^2 sideways: Coulomb friction (mu 1 x a load of about 69) holds it; a
  // pyramid bound of 1 (a force) does not.
  ModelConfig coulomb;
  ModelConfig pyramid;
  pyramid.friction_model = FrictionModel::kPyramid;
  pyramid.friction_mu = 1.0;
  EXPECT_LT(slide_under_push(coulomb, 300, 10), 0.05);
  EXPECT_GT(slide_under_push(pyramid, 300, 10), 0.5);
}

TEST(Biped, DampingOptionsChangeTheMotionAndAreOffByDefault) {
  ModelConfig plain;
  ModelConfig world_damped = plain;
  world_damped.linear_damping = 0.05;
  world_damped.angular_damping = 0.05;
  ModelConfig joint_damped = plain;
  joint_damped.joint_damping = 50;
  const double free_knee = knee_after(plain, 30);
  EXPECT_NE(knee_after(world_damped, 30), free_knee);
  EXPECT_NE(knee_after(joint_damped, 30), free_knee);
  EXPECT_EQ(knee_after(ModelConfig{}, 30), free_knee);  // bit for bit
  EXPECT_EQ(ModelConfig{}.friction_model, FrictionModel::kApprox1);
  EXPECT_EQ(ModelConfig{}.joint_damping, 0.0);
}

TEST(Biped, ContactBounceChangesTheMotionAndIsOffByDefault) {
  ModelConfig bouncy;
  bouncy.contact_bounce = 1.0;
  bouncy.contact_bounce_velocity_ul_s = 0.0;
  const double plain_knee = knee_after(ModelConfig{}, 60);
  EXPECT_NE(knee_after(bouncy, 60), plain_knee);
  ModelConfig off = bouncy;
  off.contact_bounce = 0.0;
  EXPECT_EQ(knee_after(off, 60), plain_knee);  // bit for bit: no bounce, no change
  EXPECT_EQ(ModelConfig{}.contact_bounce, 0.0);
}

}  // namespace
}  // namespace bipedevo
