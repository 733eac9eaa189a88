#include "worker/request_validation.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/util/digest.h"

namespace bipedevo {
namespace {

constexpr std::size_t kSettingsKept = 8;

}  // namespace

std::shared_ptr<const ModelConfig> RequestValidator::settings(const wire::Request& request) {
  if (request.model_json.empty()) {
    const auto known = settings_.find(request.settings_id);
    if (known == settings_.end()) {
      throw std::invalid_argument("unknown settings \"" + request.settings_id +
                                  "\": this connection was not sent them (resend model_json)");
    }
    return known->second;
  }
  const std::string digest = digest_hex(request.model_json);
  if (request.settings_id != digest) {
    throw std::invalid_argument("settings_id \"" + request.settings_id + "\" is not the digest of model_json (" +
                                digest + ")");
  }
  if (const auto known = settings_.find(digest); known != settings_.end()) return known->second;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(request.model_json);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("model settings are not valid JSON: ") + error.what());
  }
  auto model = std::make_shared<ModelConfig>();
  from_json(j, *model);
  model->validate();
  settings_[digest] = model;
  order_.push_back(digest);
  if (order_.size() > kSettingsKept) {
    settings_.erase(order_.front());
    order_.pop_front();
  }
  return model;
}

ValidatedRequest RequestValidator::validate(const wire::Request& request, const std::string& worker_id) {
  ValidatedRequest out;
  auto refuse_all = [&](const std::string& why) {
    for (const wire::Genome& genome : request.genomes) {
      out.refused.push_back(wire::Result{.genome_id = genome.genome_id, .worker_id = worker_id,
                                         .error = "bad request: " + why});
    }
  };
  std::shared_ptr<const EvaluationSettings> shared;
  try {
    const Controller controller = controller_from_string(request.controller);
    if (request.steps < 1 || request.steps > kMaxSteps) {
      throw std::invalid_argument("steps must be in [1, " + std::to_string(kMaxSteps) + "], got " +
                                  std::to_string(request.steps));
    }
    shared = std::make_shared<const EvaluationSettings>(
        EvaluationSettings{.controller = controller, .steps = static_cast<int>(request.steps), .model = *settings(request)});
  } catch (const std::exception& error) {
    refuse_all(error.what());
    return out;
  }
  for (const wire::Genome& genome : request.genomes) {
    try {
      validate_genes(genome.genes, shared->controller);
    } catch (const std::exception& error) {
      out.refused.push_back(wire::Result{.genome_id = genome.genome_id, .worker_id = worker_id,
                                         .error = std::string("bad request: ") + error.what()});
      continue;
    }
    out.tasks.push_back(PoolTask{.genome_id = genome.genome_id, .genes = genome.genes, .settings = shared});
  }
  return out;
}

}  // namespace bipedevo
