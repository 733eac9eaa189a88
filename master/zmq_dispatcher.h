// The ZeroMQ evaluator: a ROUTER socket that leases genomes to workers (proto/README.md). It
// wires the socket to its parts: the worker table (who is there, credit, liveness), the lease
// book (what is queued, in flight, done) and the verifier (second opinions, the referee).
// Workers announce a capacity (their credit window); each gets up to that many requests in
// flight. A worker silent for heartbeat_timeout_ms is dropped and its leases re-queued, so no
// genome is lost; results land by genome id, so their arrival order does not matter.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "common/util/logging.h"
#include "common/net/wire_codec.h"
#include "master/evaluator.h"
#include "master/lease_book.h"
#include "master/verifier.h"
#include "master/worker_table.h"

namespace bipedevo {

struct DispatcherConfig {
  std::string bind = "tcp://127.0.0.1:5555";
  std::string run_id;
  int heartbeat_interval_ms = wire::kHeartbeatIntervalMs;
  int heartbeat_timeout_ms = wire::kHeartbeatTimeoutMs;
  std::string curve_secret_key;  // non-empty: CURVE server (a CurveAuthenticator must exist)
  // Share of results re-evaluated on a different worker before they count (0: none, 1: all).
  // Which genomes are checked depends only on their id and the salt, never on timing.
  double verify_fraction = 0;
  std::uint64_t verify_salt = 0;
  // Admit benchmark workers that answer without simulating (bipedevo-worker --null-evaluation).
  bool allow_null_workers = false;
};

class ZmqDispatcher final : public Evaluator {
 public:
  // Binds at once; throws std::runtime_error naming the endpoint if it cannot (e.g. in use).
  ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, EvaluationSettings settings,
                const std::atomic<bool>& stop_requested);

  // The bound endpoint, with the port the system chose for "tcp://127.0.0.1:*".
  [[nodiscard]] std::string endpoint() const;
  // Serves hellos (and the participants) until `count` workers are connected. Throws Interrupted.
  void wait_for_workers(std::size_t count);

  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks) override;
  [[nodiscard]] EvaluatorCounters counters() const override;
  [[nodiscard]] std::vector<WorkerRow> workers() const override;
  [[nodiscard]] const DispatcherIncidents& incidents() const { return incidents_; }
  // One log line with every incident count (at the end of a run).
  void log_incidents() const;

 private:
  using Clock = WorkerTable::Clock;

  void poll_once(std::chrono::milliseconds timeout);
  void handle(const std::string& identity, const std::string& payload);
  void on_hello(const std::string& identity, const wire::Hello& hello);
  void on_result(const std::string& identity, const wire::Result& result);
  void on_refused_result(const std::string& identity, WorkerTable::Worker& worker, std::size_t index,
                         const wire::Result& result, const std::string& why);
  void on_second_opinion(std::size_t index, const EvaluationResult& value, const std::string& identity);
  void exclude(const std::string& identity, std::uint64_t genome_id, double claimed, double truth);
  void dispatch();
  // Sends `identity` its next batch; false when there was nothing it may take.
  bool send_batch(const std::string& identity);
  void housekeeping();
  // Copies the live figures for other threads (counters(), workers()); at most every 50 ms
  // unless `now`.
  void publish(bool now = false);
  void drop_worker(const std::string& identity, const char* why);
  // Leases go back to the front of their queues (the worker that held them is gone).
  std::size_t requeue(const std::set<std::uint64_t>& leases);
  bool send(const std::string& identity, const wire::Message& message);
  [[nodiscard]] std::string build_request(std::span<const std::size_t> indices, bool with_settings) const;

  DispatcherConfig config_;
  EvaluationSettings settings_;
  std::string model_json_;
  std::string settings_id_;  // digest of model_json_
  const std::atomic<bool>& stop_requested_;
  zmq::socket_t router_;
  WorkerTable workers_;
  LeaseBook leases_;
  Verifier verifier_;
  Clock::time_point last_heartbeat_ = Clock::now();
  Clock::time_point last_silence_check_ = Clock::now();
  Clock::time_point last_waiting_log_{};
  DispatcherIncidents incidents_;
  EvaluationTimes times_;
  log::Throttle throttle_;  // per-message refusal logs
  // What other threads read: written by publish() on the dispatcher's thread.
  mutable std::mutex published_mutex_;
  EvaluatorCounters published_;
  std::vector<WorkerRow> published_workers_;
  Clock::time_point last_publish_{};
};

}  // namespace bipedevo
