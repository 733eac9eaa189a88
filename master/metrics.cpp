#include "master/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <prometheus/collectable.h>
#include <prometheus/exposer.h>
#include <prometheus/metric_family.h>

#include "common/util/logging.h"

namespace bipedevo {

using prometheus::ClientMetric;
using prometheus::MetricFamily;
using prometheus::MetricType;

class MetricsCollector final : public prometheus::Collectable {
 public:
  MetricsCollector(const ProgressBoard& board, const Evaluator& evaluator, const std::atomic<std::uint64_t>* refused)
      : board_(board), evaluator_(evaluator), status_refused_(refused) {}

  std::vector<MetricFamily> Collect() const override {
    const EvaluatorCounters c = evaluator_.counters();
    std::vector<MetricFamily> out;
    const auto gauge = [&](const char* name, const char* help, double value) {
      ClientMetric m;
      m.gauge.value = value;
      out.push_back({name, help, MetricType::Gauge, {m}});
    };
    const auto counter = [&](const char* name, const char* help, double value) {
      ClientMetric m;
      m.counter.value = value;
      out.push_back({name, help, MetricType::Counter, {m}});
    };
    {
      const std::lock_guard lock(board_.mutex);
      MetricFamily by_stop{"bipedevo_evaluations_total",
                           "Evaluations completed by this master process, by stop reason (counted per generation)",
                           MetricType::Counter, {}};
      for (int i = 0; i < kStopReasonCount; ++i) {
        ClientMetric m;
        m.label = {{"stop", to_string(static_cast<StopReason>(i))}};
        m.counter.value = static_cast<double>(board_.evaluations_by_stop[static_cast<std::size_t>(i)]);
        by_stop.metric.push_back(m);
      }
      out.push_back(by_stop);
      gauge("bipedevo_generation", "Generations completed", static_cast<double>(board_.history.size()));
      gauge("bipedevo_generations", "Generations the run is configured for", board_.generations);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      gauge("bipedevo_best_fitness", "Best fitness of the last completed generation (ul)", board_.history.empty() ? nan : board_.best);
      gauge("bipedevo_mean_fitness", "Mean fitness of the last completed generation (ul)", board_.history.empty() ? nan : board_.mean);
      gauge("bipedevo_finished", "1 once the run has completed its last generation",
            board_.state == RunPhase::kFinished ? 1 : 0);
      // A run of islands: one series per island (at most --islands' 1,000), and its migrations.
      if (!board_.history.empty() && !board_.history.back().island_best.empty()) {
        const std::vector<double>& last = board_.history.back().island_best;
        MetricFamily islands{"bipedevo_island_best_fitness",
                             "A run of islands: each island's best fitness in the last generation every island completed (ul)",
                             MetricType::Gauge, {}};
        for (std::size_t k = 0; k < last.size(); ++k) {
          ClientMetric m;
          m.label = {{"island", std::to_string(k)}};
          m.gauge.value = last[k];
          islands.metric.push_back(m);
        }
        out.push_back(islands);
        gauge("bipedevo_islands", "Islands of the run", static_cast<double>(last.size()));
        counter("bipedevo_migrations_total", "Migrations among the generations every island completed",
                static_cast<double>(std::count_if(board_.history.begin(), board_.history.end(),
                                                  [](const GenerationRow& row) { return row.migration; })));
      }
    }
    counter("bipedevo_evaluations_done_total", "Evaluations completed by the evaluator, live (within a generation too)",
            static_cast<double>(c.evaluations_done));
    gauge("bipedevo_workers_connected", "Workers connected (in-process threads under --local-threads)", c.workers_connected);
    gauge("bipedevo_evaluations_in_flight", "Evaluations leased to workers and not yet answered", static_cast<double>(c.in_flight));
    gauge("bipedevo_evaluations_queued", "Evaluations waiting for a worker", static_cast<double>(c.queued));
    const DispatcherIncidents& i = c.incidents;
    counter("bipedevo_redispatched_total", "Leases re-queued (a worker lost or restarted)", static_cast<double>(i.redispatched));
    counter("bipedevo_late_results_total", "Results for genomes already done or never asked of the sender",
            static_cast<double>(i.late_results));
    counter("bipedevo_workers_lost_total", "Workers dropped after the heartbeat timeout", static_cast<double>(i.workers_lost));
    counter("bipedevo_liars_excluded_total", "Workers excluded for a result that differed from the master's",
            static_cast<double>(i.liars_excluded));
    counter("bipedevo_verified_total", "Results confirmed by a second worker", static_cast<double>(i.verified));
    MetricFamily rejected{"bipedevo_rejected_messages_total", "Messages refused, by kind", MetricType::Counter, {}};
    const std::pair<const char*, std::uint64_t> kinds[] = {
        {"malformed", i.malformed_messages}, {"unexpected", i.unexpected_messages},
        {"unknown_worker", i.unknown_workers}, {"worker_error", i.worker_errors},
        {"status", status_refused_ != nullptr ? status_refused_->load() : 0}};
    for (const auto& [kind, count] : kinds) {
      ClientMetric m;
      m.label = {{"kind", kind}};
      m.counter.value = static_cast<double>(count);
      rejected.metric.push_back(m);
    }
    out.push_back(rejected);
    ClientMetric h;
    h.histogram.sample_count = c.times.count;
    h.histogram.sample_sum = c.times.sum;
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b < EvaluationTimes::kBounds.size(); ++b) {
      cumulative += c.times.buckets[b];
      h.histogram.bucket.push_back({cumulative, EvaluationTimes::kBounds[b]});
    }
    h.histogram.bucket.push_back({c.times.count, std::numeric_limits<double>::infinity()});
    out.push_back({"bipedevo_evaluation_seconds", "Time of one evaluation, as the evaluating process measured it",
                   MetricType::Histogram, {h}});
    return out;
  }

 private:
  const ProgressBoard& board_;
  const Evaluator& evaluator_;
  const std::atomic<std::uint64_t>* status_refused_;
};

MetricsServer::MetricsServer(const std::string& bind, const ProgressBoard& board, const Evaluator& evaluator,
                             const std::atomic<std::uint64_t>* status_refused)
    : collector_(std::make_shared<MetricsCollector>(board, evaluator, status_refused)) {
  try {
    // Two threads: scrapes are rare; a client holding connections open cannot starve the run.
    exposer_ = std::make_unique<prometheus::Exposer>(
        std::vector<std::string>{"listening_ports", bind, "num_threads", "2", "request_timeout_ms", "5000",
                                 "enable_keep_alive", "no"});
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot serve metrics on " + bind + ": " + error.what());
  }
  exposer_->RegisterCollectable(collector_);
  log::get()->info("Prometheus metrics on http://{}/metrics", bind);
}

MetricsServer::~MetricsServer() = default;

}  // namespace bipedevo
