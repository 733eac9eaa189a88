// BENCHMARKS ONLY (bipedevo-worker --null-evaluation): answers every genome at once without
// simulating (fitness = the mean gene, steps 1, stop "fell"), over `connections` sockets, each
// a worker to the master, so that one process can load a master's dispatch with hundreds of
// workers. A master admits such workers only with --allow-null-workers.
#pragma once

#include <atomic>

#include "worker/worker_config.h"

namespace bipedevo {

int run_null_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested);

}  // namespace bipedevo
