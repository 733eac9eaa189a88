// bipedevo-worker's one configuration for serving a master, parsed and validated in main.
// Knows no network library: the --eval process never loads ZeroMQ (worker/worker_main.h).
#pragma once

#include <string>

#include "common/net/wire_codec.h"

namespace bipedevo {

struct WorkerConfig {
  std::string connect = "tcp://127.0.0.1:5555";
  int threads = 1;
  int window_per_thread = 2;        // requests in flight per thread (hides the round trip)
  int heartbeat_interval_ms = wire::kHeartbeatIntervalMs;
  int heartbeat_timeout_ms = wire::kHeartbeatTimeoutMs;  // master silent this long: reconnect
  int reconnect_min_ms = 100;
  int reconnect_max_ms = 5000;
  int max_runtime_s = 0;            // > 0: exit after this long (tests, batch systems)
  // Benchmarks only: answer every genome at once, without simulating (fitness = the mean gene,
  // steps 1, stop "fell"), over `connections` sockets, each a worker to the master. A master
  // accepts such workers only with --allow-null-workers.
  bool null_evaluation = false;
  int connections = 1;
  std::string log_level = "info";
  // CURVE: the master's public key file and this worker's secret key file (both or neither).
  std::string curve_server_key;
  std::string curve_secret_key;

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

}  // namespace bipedevo
