// What a genome means under its settings, as JSON for tools (bipedevo-worker --describe): the
// gene layout, the decoded body, the initial commands, the settings. The tools ask this instead
// of copying the decoding.
#pragma once

#include <nlohmann/json.hpp>

#include "common/sim/genome.h"

namespace bipedevo {

// Throws std::invalid_argument for a genome or settings that do not validate.
[[nodiscard]] nlohmann::json describe_genome(const GenomeFile& genome, const ModelConfig& model);

}  // namespace bipedevo
