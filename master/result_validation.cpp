#include "master/result_validation.h"

#include <algorithm>
#include <cmath>

namespace bipedevo {

Checked<EvaluationResult> validate_result(const wire::Result& result, int max_steps, bool descriptors) {
  if (!result.error.empty()) {
    return Checked<EvaluationResult>::refused("the worker could not evaluate it: " + result.error);
  }
  EvaluationResult value;
  try {
    value.stop = stop_reason_from_string(result.stop);
  } catch (const std::invalid_argument& error) {
    return Checked<EvaluationResult>::refused(error.what());
  }
  if (result.steps < 1 || static_cast<std::int64_t>(result.steps) > max_steps) {
    return Checked<EvaluationResult>::refused(std::to_string(result.steps) + " steps, requested " +
                                              std::to_string(max_steps));
  }
  if (!std::isfinite(result.fitness)) {
    return Checked<EvaluationResult>::refused("fitness is not finite");
  }
  if (descriptors) {
    if (result.descriptors.size() != kGaitDescriptorCount) {
      return Checked<EvaluationResult>::refused(std::to_string(result.descriptors.size()) + " gait descriptors, asked for " +
                                                std::to_string(kGaitDescriptorCount) + " (a worker older than them?)");
    }
    value.descriptors.emplace();
    std::copy(result.descriptors.begin(), result.descriptors.end(), value.descriptors->begin());
  }
  value.steps = static_cast<int>(result.steps);
  value.fitness = result.fitness;
  return Checked<EvaluationResult>::ok(value);
}

}  // namespace bipedevo
