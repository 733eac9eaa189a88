// What a genome means under its settings, as JSON for tools (bipedevo-worker --describe): the
// gene layout, the decoded body, the initial commands, the settings. The tools ask this instead
// of copying the decoding.
#pragma once

#include <nlohmann/json.hpp>

#include "common/sim/body_plan.h"
#include "common/sim/genome.h"

namespace bipedevo {

// With `body` (a URDF file's), the layout is that body's and the body is described by its legs
// instead of the decoded morphology. Throws std::invalid_argument for a genome or settings that
// do not validate.
[[nodiscard]] nlohmann::json describe_genome(const GenomeFile& genome, const ModelConfig& model,
                                             const BodyPlan* body = nullptr);

}  // namespace bipedevo
