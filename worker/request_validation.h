// Checks an EvaluationRequest before any work is done on it: controller, steps, settings, and
// each genome's genes.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/net/wire_codec.h"
#include "worker/evaluation_pool.h"

namespace bipedevo {

struct ValidatedRequest {
  std::vector<PoolTask> tasks;        // the genomes to evaluate
  std::vector<wire::Result> refused;  // error results for the rest (the master re-queues them)
};

class RequestValidator {
 public:
  // A problem of the whole request (controller, steps, settings) refuses all its genomes; a bad
  // genome refuses only itself. Each error names what is wrong.
  ValidatedRequest validate(const wire::Request& request, const std::string& worker_id);

 private:
  // The settings texts received (the model, and the body if any), by digest, newest last (a few:
  // a master sends one per run).
  std::shared_ptr<const SentSettings> settings(const wire::Request& request);
  std::map<std::string, std::shared_ptr<const SentSettings>> settings_;
  std::deque<std::string> order_;
};

}  // namespace bipedevo
