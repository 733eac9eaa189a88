// bipedevo-worker's one configuration for serving a master, parsed and validated in main.
// Knows no network library: the --eval process never loads ZeroMQ (worker/worker_main.h).
#pragma once

#include <string>

#include "common/net/wire_codec.h"
#include "common/util/fields.h"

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
  // With null_evaluation: each socket stands for one core that takes its genomes one at a time
  // and answers each after the cost drawn for it (by a hash of its genes) from this file: one
  // evaluation's cost in microseconds per line (bench/barrier.sh makes it from a real run),
  // times time_dilation. Empty: answer at once.
  std::string sleep_costs;
  double time_dilation = 1;
  std::string log_level = "info";
  // CURVE: the master's public key file and this worker's secret key file (both or neither).
  std::string curve_server_key;
  std::string curve_secret_key;

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

// WorkerConfig's one field list of serving flags: visit(flag key, field, help, range); the
// flags, their help and validate's range checks come from it (--connect is added by main).
template <typename Config, typename Visitor>
void visit_worker_fields(Config& c, Visitor&& visit) {
  visit("threads", c.threads, "evaluation threads", Range{1, 1024});
  visit("window", c.window_per_thread, "requests in flight per thread", Range{1, 64});
  visit("heartbeat_interval_ms", c.heartbeat_interval_ms, "heartbeat period", Range{10, 60'000});
  visit("heartbeat_timeout_ms", c.heartbeat_timeout_ms, "master silent this long: reconnect", Range{20, 600'000});
  visit("reconnect_max_ms", c.reconnect_max_ms, "longest back-off between reconnections", Range{1, 600'000});
  visit("max_runtime_s", c.max_runtime_s, "exit after this many seconds (0: never)", Range{0, 100'000'000});
  visit("null_evaluation", c.null_evaluation,
        "BENCHMARKS ONLY: answer every genome at once without simulating (fitness = mean gene); a master accepts "
        "it only with --allow-null-workers",
        Switch{});
  visit("connections", c.connections, "with --null-evaluation: connect this many worker sockets from this process",
        Range{1, 4096});
  visit("sleep_costs", c.sleep_costs,
        "with --null-evaluation: each socket a core answering its genomes one at a time after a cost drawn by their "
        "genes from FILE (microseconds per line)",
        Unbounded{});
  visit("time_dilation", c.time_dilation, "with --sleep-costs: multiply every cost by this", Range{1e-3, 1e6});
  visit("log_level", c.log_level, "trace, debug, info, warn, error", Unbounded{});
  visit("curve_server_key", c.curve_server_key, "CURVE: the master's public key file", Unbounded{});
  visit("curve_secret_key", c.curve_secret_key, "CURVE: this worker's secret key file", Unbounded{});
}

}  // namespace bipedevo
