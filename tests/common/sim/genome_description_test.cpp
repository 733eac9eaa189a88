// What --describe tells the tools: the decoding the simulation itself uses.
#include "common/sim/genome_description.h"

#include <gtest/gtest.h>

#include "common/sim/biped_model.h"

namespace bipedevo {
namespace {

TEST(GenomeDescription, ReportsTheLayoutTheBodyAndTheInitialCommandsAsDecoded) {
  GenomeFile genome{.controller = Controller::kGlobal, .genes = std::vector<double>(72, 0.0)};
  const GenomeLayout layout = layout_for(Controller::kGlobal);
  genome.genes[static_cast<std::size_t>(layout.weights())] = 1.0;  // lower leg radius: the top of its range
  genome.genes[static_cast<std::size_t>(layout.initial_commands_offset())] = -1.0;  // left knee: fully flexed
  const ModelConfig model;
  const nlohmann::json d = describe_genome(genome, model);
  EXPECT_EQ(d.at("genes"), 72);
  EXPECT_EQ(d.at("layout").at("weights"), 63);
  EXPECT_EQ(d.at("layout").at("initial_commands_offset"), 66);
  const Morphology m = decode_morphology(genome.genes, genome.controller, model);
  EXPECT_EQ(d.at("morphology").at("lower_leg_radius_ul"), m.lower_leg_radius_ul);
  EXPECT_EQ(d.at("morphology").at("lower_leg_radius_ul"), model.limb_radius_max_ul);
  EXPECT_EQ(d.at("body").at("limb_length_ul"), model.limb_length_ul());
  EXPECT_EQ(d.at("initial_commands").at(0).at("command"), "left_knee");
  EXPECT_EQ(d.at("initial_commands").at(0).at("angle_rad"), model.knee_min_rad);
  EXPECT_EQ(d.at("initial_commands").size(), 6u);
}

TEST(GenomeDescription, RefusesAGenomeOfTheWrongLength) {
  const GenomeFile genome{.controller = Controller::kDecoupled, .genes = std::vector<double>(72, 0.0)};
  EXPECT_THROW((void)describe_genome(genome, ModelConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace bipedevo
