#include "common/sim/genome.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/sim/biped_model.h"
#include "common/util/digest.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(Genome, ScalesAGeneLinearlyOntoItsRange) {
  EXPECT_DOUBLE_EQ(scale_gene(-1.0, 0.04, 0.16), 0.04);
  EXPECT_DOUBLE_EQ(scale_gene(1.0, 0.04, 0.16), 0.16);
  EXPECT_NEAR(scale_gene(0.0, 0.04, 0.16), 0.10, 1e-15);
}

TEST(Genome, DecodesMorphologyGenesAfterTheWeights) {
  std::vector<double> genes(60, 0.0);
  genes[51] = -1.0;  // lower leg
  genes[52] = 1.0;   // upper leg
  genes[53] = 0.5;   // waist
  const Morphology m = decode_morphology(genes, Controller::kDecoupled, ModelConfig{});
  EXPECT_DOUBLE_EQ(m.lower_leg_radius_ul, 0.04);
  EXPECT_DOUBLE_EQ(m.lower_leg_mass_um, 0.1);
  EXPECT_DOUBLE_EQ(m.upper_leg_radius_ul, 0.16);
  EXPECT_DOUBLE_EQ(m.upper_leg_mass_um, 0.4);
  EXPECT_NEAR(m.waist_radius_ul, 0.13, 1e-15);
  EXPECT_NEAR(m.waist_mass_um, 0.325, 1e-15);
}

TEST(Genome, JointRangeMapsUnitValuesToAnglesAndBack) {
  const BipedModel model = BipedModel::build(ModelConfig{}, Morphology{});
  const JointRange& knee = model.range(LegJoint::kKnee);
  EXPECT_DOUBLE_EQ(knee.from_unit(1.0), 0.0);
  EXPECT_DOUBLE_EQ(knee.from_unit(-1.0), -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(knee.to_unit(-std::numbers::pi / 4), 0.0);
  EXPECT_DOUBLE_EQ(knee.to_unit(1.0), 1.0);  // beyond the stop: clamped
  const JointRange& roll = model.range(LegJoint::kHipRoll);
  EXPECT_DOUBLE_EQ(roll.from_unit(-1.0), -std::numbers::pi / 10);
  EXPECT_DOUBLE_EQ(roll.from_unit(1.0), std::numbers::pi / 12);
}

TEST(Genome, RoundsGenesToTwoDecimals) {
  EXPECT_DOUBLE_EQ(round_gene(0.123), 0.12);
  EXPECT_DOUBLE_EQ(round_gene(-0.987), -0.99);
}

TEST(Genome, RejectsTheWrongLengthNamingBoth) {
  std::vector<double> genes(59, 0.0);
  EXPECT_THAT(error_of([&] { validate_genes(genes, Controller::kDecoupled); }),
              HasSubstr("must have 60 genes, got 59"));
  std::vector<double> sixty(60, 0.0);
  EXPECT_THAT(error_of([&] { validate_genes(sixty, Controller::kGlobal); }), HasSubstr("must have 72 genes, got 60"));
}

TEST(Genome, RejectsNaNAndOutOfRangeGenesNamingTheGene) {
  std::vector<double> genes(60, 0.0);
  genes[17] = std::nan("");
  EXPECT_THAT(error_of([&] { validate_genes(genes, Controller::kDecoupled); }), HasSubstr("gene 17 is not a finite"));
  genes[17] = 0.0;
  genes[42] = 1.5;
  EXPECT_THAT(error_of([&] { validate_genes(genes, Controller::kDecoupled); }),
              HasSubstr("gene 42 must be in [-1, 1], got 1.5"));
}

class GenomeFileTest : public ::testing::Test {
 protected:
  std::filesystem::path dir_ = std::filesystem::temp_directory_path() /
                               ("bipedevo-genome-test-" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
};

TEST_F(GenomeFileTest, RoundTripsGenesFitnessAndSettings) {
  GenomeFile file{.controller = Controller::kGlobal, .genes = std::vector<double>(72, 0.25), .fitness = 7.5,
                  .origin = "test", .settings = ModelConfig{}};
  save_genome_file(dir_ / "g.json", file);
  const GenomeFile back = load_genome_file(dir_ / "g.json");
  EXPECT_EQ(back.controller, Controller::kGlobal);
  EXPECT_EQ(back.genes, file.genes);
  EXPECT_EQ(back.fitness, 7.5);
  ASSERT_TRUE(back.settings.has_value());
  EXPECT_EQ(*back.settings, ModelConfig{});
}

TEST_F(GenomeFileTest, NamesTheProblemOfABadFile) {
  EXPECT_THAT(error_of([&] { load_genome_file(dir_ / "missing.json"); }), HasSubstr("cannot open file"));
  EXPECT_THAT(error_of([&] { load_genome_file(write("bad.json", "{\"controller\": ")); }), HasSubstr("not valid JSON"));
  EXPECT_THAT(error_of([&] { load_genome_file(write("c.json", R"({"controller": "cpg", "genes": []})")); }),
              HasSubstr("controller must be"));
  EXPECT_THAT(error_of([&] { load_genome_file(write("s.json", R"({"controller": "decoupled", "genes": [0, "x"]})")); }),
              HasSubstr("gene 1 is not a number"));
  EXPECT_THAT(error_of([&] { load_genome_file(write("n.json", R"({"controller": "decoupled"})")); }),
              HasSubstr("needs \"genes\""));
  const std::string unknown_setting =
      nlohmann::json{{"controller", "decoupled"}, {"genes", std::vector<double>(60, 0)}, {"settings", {{"dt", 1}}}}.dump();
  EXPECT_THAT(error_of([&] { load_genome_file(write("u.json", unknown_setting)); }),
              HasSubstr("unknown model setting \"dt\""));
}

TEST(ModelConfig, ValidationQuotesTheValueAndTheRange) {
  ModelConfig config;
  config.time_step_s = 0.5;
  EXPECT_THAT(error_of([&] { config.validate(); }), HasSubstr("time_step_s must be in [1e-05, 0.1], got 0.5"));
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

// splitmix64's published sequence from state 0, and its unit interval: the noise and the
// verification sample are the same numbers on every machine.
TEST(Digest, Splitmix64GivesItsKnownSequence) {
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafull);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454full);
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(~0ull), 1.0);
}

}  // namespace
}  // namespace bipedevo
