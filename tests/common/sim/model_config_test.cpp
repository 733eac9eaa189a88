// The model's settings: validation, JSON, fingerprints.
#include "common/sim/model_config.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/error_of.h"

#include "common/sim/genome.h"
#include "common/util/digest.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;
using testing_support::error_of;

TEST(ModelConfig, ValidationQuotesTheValueAndTheRange) {
  ModelConfig config;
  config.time_step_s = 0.5;
  EXPECT_THAT(error_of([&] { config.validate(); }), HasSubstr("time_step_s must be in [1e-05, 0.1], got 0.5"));
}

TEST(ModelConfig, APushMustEndWithinItsInterval) {
  ModelConfig config;
  config.evaluation_push_interval_steps = 100;
  config.evaluation_push_steps = 50;
  config.validate();
  config.evaluation_push_steps = 51;
  EXPECT_THAT(error_of([&] { config.validate(); }),
              HasSubstr("evaluation_push_steps (51) must be at most half of evaluation_push_interval_steps (100)"));
}

TEST(ModelConfig, BarsMustBeShallowerThanTheirSpacing) {
  ModelConfig config;
  config.terrain = Terrain::kBars;
  config.bar_height_ul = 0.05;
  config.bar_depth_ul = 0.5;
  config.validate();
  config.bar_depth_ul = 2.0;
  EXPECT_THAT(error_of([&] { config.validate(); }), HasSubstr("bar_depth_ul (2) must be below bar_spacing_ul (1)"));
}

TEST(ModelConfig, CleanTrialsNeedNoiseOrPushes) {
  ModelConfig config;
  config.evaluation_clean_trials = 1;
  EXPECT_THAT(error_of([&] { config.validate(); }),
              HasSubstr("evaluation_clean_trials (1) needs evaluation_noise_force, evaluation_push_force or evaluation_friction_spread"));
  config.evaluation_push_force = 40;
  config.evaluation_noise_trials = 2;
  config.validate();
}

TEST(ModelConfig, ActuatorRoundTripsThroughJsonAndNamesItsChoices) {
  ModelConfig config;
  config.actuator = Actuator::kCompliantMotor;
  config.actuator_feedback_gain = 60;
  const nlohmann::json j = config;
  EXPECT_EQ(j.at("actuator"), "compliant_motor");
  EXPECT_EQ(j.get<ModelConfig>(), config);
  nlohmann::json bad = j;
  bad["actuator"] = "hydraulic";
  EXPECT_THAT(error_of([&] { (void)bad.get<ModelConfig>(); }),
              HasSubstr("actuator must be velocity_motor or compliant_motor, got \"hydraulic\""));
  config.actuator_feedback_gain = 0;
  EXPECT_THAT(error_of([&] { config.validate(); }), HasSubstr("actuator_feedback_gain must be in"));
}

TEST(ModelConfig, FingerprintChangesWithAnySetting) {
  ModelConfig a, b;
  EXPECT_EQ(settings_fingerprint(a), settings_fingerprint(b));
  b.friction_mu = 0.9;
  EXPECT_NE(settings_fingerprint(a), settings_fingerprint(b));
}

TEST(ModelConfig, FingerprintNamesOnlyTheSettingsThatDifferFromTheDefaults) {
  // So a parameter added later at a default that keeps the old behaviour (as `actuator` was)
  // leaves the fingerprints an older binary wrote, and so the resume of its runs, valid.
  ModelConfig config;
  EXPECT_EQ(settings_fingerprint(config), digest_hex("{}"));
  config.friction_mu = 0.9;
  EXPECT_EQ(settings_fingerprint(config), digest_hex(R"({"friction_mu":0.9})"));
  config.actuator = Actuator::kCompliantMotor;
  EXPECT_EQ(settings_fingerprint(config), digest_hex(R"({"actuator":"compliant_motor","friction_mu":0.9})"));
}

}  // namespace
}  // namespace bipedevo
