#include "worker/request_validation.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace bipedevo {

PoolTask RequestValidator::validate(const wire::Request& request) {
  PoolTask task{.genome_id = request.genome_id, .steps = static_cast<int>(request.steps)};
  task.controller = controller_from_string(request.controller);
  validate_genes(request.genes, task.controller);
  if (request.steps < 1 || request.steps > 10'000'000) {
    throw std::invalid_argument("steps must be in [1, 10000000], got " + std::to_string(request.steps));
  }
  if (!model_ || request.model_json != model_text_) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(request.model_json);
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument(std::string("model settings are not valid JSON: ") + error.what());
    }
    ModelConfig model;
    from_json(j, model);
    model.validate();
    model_text_ = request.model_json;
    model_ = model;
  }
  task.model = *model_;
  task.genes = request.genes;
  return task;
}

}  // namespace bipedevo
