#include "common/sim/genome_description.h"

#include <array>

#include "common/sim/biped_model.h"
#include "common/sim/urdf_body.h"

namespace bipedevo {

nlohmann::json describe_genome(const GenomeFile& genome, const ModelConfig& model, const BodyPlan* body_file) {
  const int pairs = body_file != nullptr ? body_file->pairs() : 1;
  const int joints = body_file != nullptr ? body_file->leg_joints() : 3;
  validate_genes(genome.genes, genome.controller, pairs, joints);
  model.validate();
  const GenomeLayout layout = layout_for(genome.controller, pairs, joints);
  const BipedModel body = body_file != nullptr
                              ? BipedModel::from_plan(model, *body_file)
                              : BipedModel::build(model, decode_morphology(genome.genes, genome.controller, model));
  // The initial commands in the gene order (genome.h), each with the joint it drives.
  constexpr std::array<std::pair<const char*, LegJoint>, 3> kLeft{
      {{"knee", LegJoint::kKnee}, {"hip_roll", LegJoint::kHipRoll}, {"hip_pitch", LegJoint::kHipPitch}}};
  constexpr std::array<std::pair<const char*, LegJoint>, 3> kRight{
      {{"hip_pitch", LegJoint::kHipPitch}, {"hip_roll", LegJoint::kHipRoll}, {"knee", LegJoint::kKnee}}};
  nlohmann::json commands = nlohmann::json::array();
  // The paper's leg in its gene order (kLeft, kRight); a leg of other than three joints trunk to
  // foot, each command named by its URDF joint.
  for (int leg = 0; leg < body.legs(); ++leg) {
    const auto& order = body.lateral_sign(leg) > 0 ? kLeft : kRight;
    const std::vector<LegAxis> axes = body.body.axes(leg);
    for (int k = 0; k < joints; ++k) {
      const double unit = genome.genes[static_cast<std::size_t>(layout.initial_commands_offset() + joints * leg + k)];
      std::string command = body.body.joint_name(axes[static_cast<std::size_t>(k)]);
      int axis = k;
      if (joints == 3) {
        const auto& [name, joint] = order[static_cast<std::size_t>(k)];
        command = body.body.legs[static_cast<std::size_t>(leg)].name() + "_" + name;
        axis = static_cast<int>(joint);
      }
      commands.push_back({{"command", command}, {"gene", unit}, {"angle_rad", body.command_range(axis).from_unit(unit)}});
    }
  }
  nlohmann::json weight_blocks = nlohmann::json::array();
  for (int set = 0; set < layout.weight_sets(); ++set) {
    nlohmann::json legs = nlohmann::json::array();
    for (int leg = 0; leg < body.legs(); ++leg) {
      if (layout.networks == 1 || leg / 2 == set) legs.push_back(body.body.legs[static_cast<std::size_t>(leg)].name());
    }
    weight_blocks.push_back({{"offset", set * layout.network_weights()}, {"legs", legs}});
  }
  nlohmann::json j = {
      {"controller", to_string(genome.controller)},
      {"genes", layout.genes()},
      {"layout",
       {{"inputs", layout.inputs}, {"hidden", layout.hidden}, {"outputs", layout.outputs},
        {"networks", layout.networks}, {"contralateral", layout.contralateral}, {"weights", layout.weights()},
        {"pairs", layout.pairs}, {"leg_joints", layout.leg_joints}, {"network_weights", layout.network_weights()},
        {"weight_blocks", weight_blocks},
        {"morphology_offset", layout.weights()}, {"initial_commands_offset", layout.initial_commands_offset()}}},
      {"initial_commands", commands},
      {"settings", model},
      {"settings_fingerprint", settings_fingerprint(model)}};
  if (body_file != nullptr) {
    nlohmann::json legs = nlohmann::json::array();
    for (const PlanLeg& leg : body_file->legs) legs.push_back(leg.name());
    j["body"] = {{"name", body_file->name}, {"digest", body_digest(*body_file)}, {"legs", legs},
                 {"links", body_file->bodies.size()}, {"waist_height_ul", body.waist_height_ul},
                 {"knee_height_ul", body.knee_height_ul}, {"morphology_genes", "not used (the body is the file's)"}};
  } else {
    const Morphology& m = body.morphology;
    j["morphology"] = {{"lower_leg_radius_ul", m.lower_leg_radius_ul}, {"lower_leg_mass_um", m.lower_leg_mass_um},
                       {"upper_leg_radius_ul", m.upper_leg_radius_ul}, {"upper_leg_mass_um", m.upper_leg_mass_um},
                       {"waist_radius_ul", m.waist_radius_ul}, {"waist_mass_um", m.waist_mass_um}};
    j["body"] = {{"limb_length_ul", body.limb_length_ul}, {"waist_width_ul", body.waist_width_ul},
                 {"socket_radius_ul", model.socket_radius_ul}, {"foot_radius_ul", model.foot_radius_ul},
                 {"foot_width_ul", model.foot_width_ul}, {"waist_height_ul", body.waist_height_ul},
                 {"knee_height_ul", body.knee_height_ul}};
  }
  if (genome.evaluation_steps) j["evaluation_steps"] = *genome.evaluation_steps;
  if (genome.fitness) j["fitness"] = *genome.fitness;
  return j;
}

}  // namespace bipedevo
