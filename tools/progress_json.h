// A progress reply as JSON: bipedevo-status --json prints it, the dashboard serves it.
#pragma once

#include <nlohmann/json.hpp>

#include "common/net/wire_codec.h"

namespace bipedevo {

// NaN (no generation yet) and a negative remaining time (unknown) become null.
[[nodiscard]] nlohmann::json number_or_null(double value);
[[nodiscard]] nlohmann::json progress_json(const wire::ProgressReply& reply, bool with_best_genes);

}  // namespace bipedevo
