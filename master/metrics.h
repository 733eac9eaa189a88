// /metrics in the Prometheus text format (prometheus-cpp's exposer, its own threads): the run's
// progress and the dispatcher's counters, read at scrape time from the progress board (under its
// mutex) and the evaluator's thread-safe counters. Names bipedevo_*, counters *_total, labels of
// bounded cardinality only (stop reason, message kind); README.md lists every metric.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "master/evaluator.h"
#include "master/progress.h"

namespace prometheus {
class Exposer;
}

namespace bipedevo {

class MetricsServer {
 public:
  // Binds at once ("127.0.0.1:9464", "[::1]:9464"); throws std::runtime_error naming the address
  // if it cannot. `status_refused` (optional) counts messages the status socket refused.
  MetricsServer(const std::string& bind, const ProgressBoard& board, const Evaluator& evaluator,
                const std::atomic<std::uint64_t>* status_refused = nullptr);
  ~MetricsServer();
  MetricsServer(const MetricsServer&) = delete;
  MetricsServer& operator=(const MetricsServer&) = delete;

 private:
  std::shared_ptr<class MetricsCollector> collector_;
  std::unique_ptr<prometheus::Exposer> exposer_;
};

}  // namespace bipedevo
