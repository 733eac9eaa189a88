// The worker's side of the protocol (proto/README.md): a DEALER that says hello, evaluates what
// it is sent on N threads, returns results, heartbeats, and reconnects with back-off when the
// master goes silent. It keeps no state that matters: kill it at any time.
#pragma once

#include <atomic>
#include <string>

#include "worker/worker_config.h"

namespace bipedevo {


// host:pid, naming this process to the master.
[[nodiscard]] std::string process_id();

// Runs until stop_requested becomes true (or max_runtime_s passes). Returns the exit code.
// Throws std::invalid_argument naming a missing or malformed CURVE key file.
int run_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested);

}  // namespace bipedevo
