#include "master/result_validation.h"

#include <cmath>

namespace bipedevo {

std::optional<EvaluationResult> validate_result(const wire::Result& result, int max_steps, std::string& why) {
  if (!result.error.empty()) {
    why = "the worker could not evaluate it: " + result.error;
    return std::nullopt;
  }
  EvaluationResult value;
  try {
    value.stop = stop_reason_from_string(result.stop);
  } catch (const std::invalid_argument& error) {
    why = error.what();
    return std::nullopt;
  }
  if (result.steps < 1 || static_cast<std::int64_t>(result.steps) > max_steps) {
    why = std::to_string(result.steps) + " steps, requested " + std::to_string(max_steps);
    return std::nullopt;
  }
  if (!std::isfinite(result.fitness)) {
    why = "fitness is not finite";
    return std::nullopt;
  }
  value.steps = static_cast<int>(result.steps);
  value.fitness = result.fitness;
  return value;
}

}  // namespace bipedevo
