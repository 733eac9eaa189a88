#include "common/cli/model_options.h"

#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/sim/model_config_fields.h"

namespace bipedevo {
namespace {

const char* group_of(ModelPart part) {
  switch (part) {
    case ModelPart::kBodyAndWorld: return "Model: body, world and controller (the paper's Table 1, the simulator)";
    case ModelPart::kTask: return "Model: the task (beyond the paper: fitness, early stops, terrain)";
    case ModelPart::kProtocol: return "Model: evaluation protocol (beyond the paper: noisy walks, pushes, frictions)";
    case ModelPart::kPolicy: return "Model: the master's selection policy";
    case ModelPart::kRound: break;
  }
  return "";
}

}  // namespace

ModelOptions add_model_options(CLI::App& app, ModelConfig& config, bool selection_policy) {
  ModelOptions options;
  visit_model_parts(config, [&](ModelPart part, const char* name, auto& field, const char* help, const auto& range) {
    if (part == ModelPart::kRound || (part == ModelPart::kPolicy && !selection_policy)) return;
    options.emplace_back(name, add_field_option(app, name, field, help, range)->group(group_of(part)));
  });
  return options;
}

ModelConfig with_given_options(const ModelConfig& base, const ModelConfig& flags, const ModelOptions& options) {
  nlohmann::json result = base;
  const nlohmann::json given = flags;
  for (const auto& [name, option] : options) {
    if (option->count() > 0) result[name] = given.at(name);
  }
  return result.get<ModelConfig>();
}

}  // namespace bipedevo
