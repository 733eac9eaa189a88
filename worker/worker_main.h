// bipedevo-worker's program: --eval GENOME.json evaluates one genome file and prints the result
// as JSON, --describe GENOME.json says what it means; --connect ENDPOINT serves a master. The
// bipedevo-worker binary links only the simulation core: to serve, it becomes
// bipedevo-worker-serve (same pid, same arguments), which links the network too and passes
// `serve`. Start-up of --eval is then the simulation's libraries only (docs/PERFORMANCE.md).
#pragma once

#include <atomic>

#include "worker/worker_config.h"

namespace bipedevo {

using ServeFunction = int (*)(const WorkerConfig& config, const std::atomic<bool>& stop_requested);

// `serve` nullptr: serving execs bipedevo-worker-serve beside this binary.
int worker_main(int argc, char** argv, ServeFunction serve);

}  // namespace bipedevo
