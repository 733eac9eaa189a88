#include "common/sim/genome_description.h"

#include "common/sim/biped_model.h"

namespace bipedevo {

nlohmann::json describe_genome(const GenomeFile& genome, const ModelConfig& model) {
  validate_genes(genome.genes, genome.controller);
  model.validate();
  const GenomeLayout layout = layout_for(genome.controller);
  const BipedModel body = BipedModel::build(model, decode_morphology(genome.genes, genome.controller, model));
  const Morphology& m = body.morphology;
  // The initial commands in the paper's gene order, each with the joint it drives.
  struct Command {
    const char* name;
    LegJoint joint;
  };
  constexpr Command kCommands[] = {{"left_knee", LegJoint::kKnee},        {"left_hip_roll", LegJoint::kHipRoll},
                                   {"left_hip_pitch", LegJoint::kHipPitch}, {"right_hip_pitch", LegJoint::kHipPitch},
                                   {"right_hip_roll", LegJoint::kHipRoll},  {"right_knee", LegJoint::kKnee}};
  nlohmann::json commands = nlohmann::json::array();
  for (int i = 0; i < GenomeLayout::kInitialCommands; ++i) {
    const double unit = genome.genes[static_cast<std::size_t>(layout.initial_commands_offset() + i)];
    commands.push_back({{"command", kCommands[i].name}, {"gene", unit},
                        {"angle_rad", body.range(kCommands[i].joint).from_unit(unit)}});
  }
  nlohmann::json j = {
      {"controller", to_string(genome.controller)},
      {"genes", layout.genes()},
      {"layout",
       {{"inputs", layout.inputs}, {"hidden", layout.hidden}, {"outputs", layout.outputs},
        {"networks", layout.networks}, {"contralateral", layout.contralateral}, {"weights", layout.weights()},
        {"morphology_offset", layout.weights()}, {"initial_commands_offset", layout.initial_commands_offset()}}},
      {"morphology",
       {{"lower_leg_radius_ul", m.lower_leg_radius_ul}, {"lower_leg_mass_um", m.lower_leg_mass_um},
        {"upper_leg_radius_ul", m.upper_leg_radius_ul}, {"upper_leg_mass_um", m.upper_leg_mass_um},
        {"waist_radius_ul", m.waist_radius_ul}, {"waist_mass_um", m.waist_mass_um}}},
      {"body",
       {{"limb_length_ul", body.limb_length_ul}, {"waist_width_ul", body.waist_width_ul},
        {"socket_radius_ul", model.socket_radius_ul}, {"foot_radius_ul", model.foot_radius_ul},
        {"foot_width_ul", model.foot_width_ul}, {"waist_height_ul", body.waist_height_ul},
        {"knee_height_ul", body.knee_height_ul}}},
      {"initial_commands", commands},
      {"settings", model},
      {"settings_fingerprint", settings_fingerprint(model)}};
  if (genome.evaluation_steps) j["evaluation_steps"] = *genome.evaluation_steps;
  if (genome.fitness) j["fitness"] = *genome.fitness;
  return j;
}

}  // namespace bipedevo
