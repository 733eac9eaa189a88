#include "worker/worker_config.h"

#include <stdexcept>

namespace bipedevo {

void WorkerConfig::validate() const {
  if (connect.empty()) throw std::invalid_argument("--connect must name the master's endpoint");
  visit_worker_fields(*this, [](const char* name, const auto& field, const char*, const auto& range) {
    require_in("--", name, field, range);
  });
  if (threads * window_per_thread > 4096) {
    throw std::invalid_argument("--threads x --window must be at most 4096, got " +
                                std::to_string(threads * window_per_thread));
  }
  if (connections > 1 && !null_evaluation) {
    throw std::invalid_argument("--connections > 1 is for --null-evaluation benchmarks; run --threads N instead");
  }
  if (!sleep_costs.empty() && !null_evaluation) {
    throw std::invalid_argument("--sleep-costs is for --null-evaluation benchmarks");
  }
  if (heartbeat_interval_ms < 10 || heartbeat_timeout_ms < 2 * heartbeat_interval_ms) {
    throw std::invalid_argument("heartbeat interval must be >= 10 ms and the timeout at least twice it");
  }
  if (curve_server_key.empty() != curve_secret_key.empty()) {
    throw std::invalid_argument("CURVE needs both --curve-server-key FILE and --curve-secret-key FILE");
  }
  if (reconnect_min_ms < 1 || reconnect_max_ms < reconnect_min_ms) {
    throw std::invalid_argument("reconnect back-off must satisfy 1 <= min <= max");
  }
}

}  // namespace bipedevo
