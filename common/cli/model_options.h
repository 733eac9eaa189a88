// Command-line flags (and config-file keys) for the model settings: --time-step-s 0.01 sets
// time_step_s. Shared by bipedevo-master, bipedevo-worker --eval and the open-loop search; grouped
// in --help by ModelConfig's part. The evaluation round (the noise round, the cut-off's threshold
// and speed) is never a flag: the master sets it for each batch.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/sim/model_config.h"

namespace bipedevo {

// The flags added, each with the setting it writes.
using ModelOptions = std::vector<std::pair<std::string, CLI::Option*>>;

// Adds one flag per setting of the body and world and of the evaluation protocol (with
// `selection_policy`, also the master's selection policy) to `app`, writing into `config`.
// Returns the options so that callers can tell which were given on the command line.
ModelOptions add_model_options(CLI::App& app, ModelConfig& config, bool selection_policy = false);

// `base` with the settings of the given options (those of add_model_options that were on the
// command line) taken from `flags`: a genome's recorded settings with the flags' changes.
[[nodiscard]] ModelConfig with_given_options(const ModelConfig& base, const ModelConfig& flags,
                                             const ModelOptions& options);

}  // namespace bipedevo
