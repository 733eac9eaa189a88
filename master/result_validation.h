// Checks a worker's EvaluationResult before the GA may see it.
#pragma once

#include <optional>
#include <string>

#include "common/sim/evaluation.h"
#include "common/net/wire_codec.h"

namespace bipedevo {

// The result as the GA sees it, or why not: a worker error, an unknown stop reason, a step
// count outside [1, max_steps], a non-finite fitness, or (when DESCRIPTORS were asked for) not
// kGaitDescriptorCount gait descriptors. Descriptors not asked for are dropped.
Checked<EvaluationResult> validate_result(const wire::Result& result, int max_steps, bool descriptors = false);

}  // namespace bipedevo
