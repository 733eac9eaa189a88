#include "common/cli/model_options.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/sim/model_config_fields.h"

namespace bipedevo {
namespace {

std::string flag_name(const char* field) {
  std::string name = field;
  std::replace(name.begin(), name.end(), '_', '-');
  return "--" + name;
}

template <typename T>
std::string default_text(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return to_string(value);
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

}  // namespace

std::vector<CLI::Option*> add_model_options(CLI::App& app, ModelConfig& config) {
  std::vector<CLI::Option*> options;
  visit_model_fields(config, [&](const char* name, auto& field, const char* help) {
    using T = std::remove_reference_t<decltype(field)>;
    const std::string flag = flag_name(name);
    const std::string description = std::string(help) + " (default " + default_text(field) + ")";
    CLI::Option* option = nullptr;
    if constexpr (std::is_enum_v<T>) {
      const auto parse = [](const std::string& text) {
        T value{};
        from_string(text, value);
        return value;
      };
      option = add_parsed_option(app, flag, field, parse, description);
    } else {
      option = app.add_option(flag, field, description);
    }
    option->group("Model");
    options.push_back(option);
  });
  return options;
}

ModelConfig with_given_options(const ModelConfig& base, const ModelConfig& flags,
                               const std::vector<CLI::Option*>& options) {
  // add_model_options made one option per field, in visit order: option i is field i.
  std::vector<std::string> fields;
  ModelConfig names = flags;
  visit_model_fields(names, [&](const char* name, auto&, const char*) { fields.emplace_back(name); });
  if (fields.size() != options.size()) throw std::logic_error("with_given_options: not add_model_options' options");
  nlohmann::json result = base;
  const nlohmann::json given = flags;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (options[i]->count() > 0) result[fields[i]] = given.at(fields[i]);
  }
  return result.get<ModelConfig>();
}

}  // namespace bipedevo
