// Command-line flags (and config-file keys) for every model setting: --time-step-s 0.01 sets
// time_step_s. Shared by bipedevo-master and bipedevo-worker --eval.
#pragma once

#include <CLI/CLI.hpp>

#include "common/sim/model_config.h"

namespace bipedevo {

// Adds one flag per ModelConfig field to `app`, in group "Model", writing into `config`.
// Returns the options so that callers can tell which were given on the command line.
std::vector<CLI::Option*> add_model_options(CLI::App& app, ModelConfig& config);

// `base` with the settings of the given options (those of add_model_options that were on the
// command line) taken from `flags`: a genome's recorded settings with the flags' changes.
[[nodiscard]] ModelConfig with_given_options(const ModelConfig& base, const ModelConfig& flags,
                                             const std::vector<CLI::Option*>& options);

}  // namespace bipedevo
