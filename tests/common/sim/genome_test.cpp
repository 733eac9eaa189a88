// Genes, their decoding, and genome files.
#include "common/sim/genome.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/error_of.h"

#include "common/sim/biped_model.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;
using testing_support::error_of;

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

}  // namespace
}  // namespace bipedevo
