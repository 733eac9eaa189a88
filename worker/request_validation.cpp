#include "worker/request_validation.h"

#include <algorithm>
#include <stdexcept>

#include "common/util/digest.h"

namespace bipedevo {
std::shared_ptr<const SentSettings> RequestValidator::settings(const wire::Request& request) {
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
  if (const auto known = settings_.find(digest); known != settings_.end()) {
    // Received again: the newest, as the master counts it.
    order_.erase(std::find(order_.begin(), order_.end(), digest));
    order_.push_back(digest);
    return known->second;
  }
  auto model = std::make_shared<const SentSettings>(parse_settings_json(request.model_json));
  settings_[digest] = model;
  order_.push_back(digest);
  if (order_.size() > wire::kSettingsKept) {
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
    const std::shared_ptr<const SentSettings> sent = settings(request);
    EvaluationSettings evaluation = evaluation_settings(request.controller, request.steps, sent->model);
    evaluation.descriptors = request.descriptors;
    evaluation.body = sent->body;
    shared = std::make_shared<const EvaluationSettings>(std::move(evaluation));
  } catch (const std::exception& error) {
    refuse_all(error.what());
    return out;
  }
  for (const wire::Genome& genome : request.genomes) {
    try {
      const GenomeLayout layout = genome_layout(*shared);
      validate_genes(genome.genes, shared->controller, layout.pairs, layout.leg_joints);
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
