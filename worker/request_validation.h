// Checks an EvaluationRequest before any work is done on it: controller, genes, steps, settings.
#pragma once

#include <optional>
#include <string>

#include "common/wire_codec.h"
#include "worker/evaluation_pool.h"

namespace bipedevo {

class RequestValidator {
 public:
  // The task to run, or throws std::exception naming what is wrong with the request.
  PoolTask validate(const wire::Request& request);

 private:
  // Parsed settings of the last request: every request of a run carries the same text.
  std::string model_text_;
  std::optional<ModelConfig> model_;
};

}  // namespace bipedevo
