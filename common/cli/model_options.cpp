#include "common/cli/model_options.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/sim/model_config_fields.h"

namespace bipedevo {
std::vector<CLI::Option*> add_model_options(CLI::App& app, ModelConfig& config) {
  std::vector<CLI::Option*> options;
  visit_model_fields(config, [&](const char* name, auto& field, const char* help, const auto& range) {
    options.push_back(add_field_option(app, name, field, help, range)->group("Model"));
  });
  return options;
}

ModelConfig with_given_options(const ModelConfig& base, const ModelConfig& flags,
                               const std::vector<CLI::Option*>& options) {
  // add_model_options made one option per field, in visit order: option i is field i.
  std::vector<std::string> fields;
  ModelConfig names = flags;
  visit_model_fields(names, [&](const char* name, auto&, const char*, const auto&) { fields.emplace_back(name); });
  if (fields.size() != options.size()) throw std::logic_error("with_given_options: not add_model_options' options");
  nlohmann::json result = base;
  const nlohmann::json given = flags;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (options[i]->count() > 0) result[fields[i]] = given.at(fields[i]);
  }
  return result.get<ModelConfig>();
}

}  // namespace bipedevo
