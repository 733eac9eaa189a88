// The ZeroMQ evaluator: a ROUTER socket that leases genomes to workers (proto/README.md). It
// wires the socket to its parts: the worker table (who is there, credit, liveness), a lease
// book per job (what is queued, in flight, done) and the verifier (second opinions, the referee).
// A job is a batch of genomes under one set of settings: a GA generation (evaluate()) or a batch
// of an evaluation-service client (submit()); several can be open at once, and the jobs of
// different owners take turns for the workers.
// Workers announce a capacity (their credit window); each gets up to that many requests in
// flight. A worker silent for heartbeat_timeout_ms is dropped and its leases re-queued, so no
// genome is lost; results land by genome id, so their arrival order does not matter.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <unordered_map>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "common/util/logging.h"
#include "common/net/wire_codec.h"
#include "master/evaluator.h"
#include "master/lease_book.h"
#include "master/owner_turns.h"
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
  ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, const std::atomic<bool>& stop_requested);

  // The bound endpoint, with the port the system chose for "tcp://127.0.0.1:*".
  [[nodiscard]] std::string endpoint() const;
  // Serves hellos (and the participants) until `count` workers are connected. Throws Interrupted.
  void wait_for_workers(std::size_t count);

  // A GA generation: one job, served until it is done.
  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks,
                                         const EvaluationSettings& settings) override;

  // Queues `tasks` (their genes are copied) under `settings` for `owner`. Owners take turns, one
  // batch to a worker each; one owner's jobs go in the order submitted. Genome ids must be unique
  // among the open jobs (std::invalid_argument otherwise).
  JobId submit(std::span<const EvaluationTask> tasks, const EvaluationSettings& settings,
               const std::string& owner = "") override;
  // Serves the workers until one of `jobs` is finished (Evaluator::wait_finished).
  std::vector<JobId> wait_finished(std::span<const JobId> jobs) override;
  [[nodiscard]] bool finished(JobId job) const;
  // The results of a finished job in task order; the job is gone afterwards.
  std::vector<EvaluationResult> take(JobId job) override;
  // Drops a job: its queued genomes are never sent, results for those in flight are ignored.
  void cancel(JobId job);
  // One turn: sends what workers may take, waits up to half a heartbeat interval for messages on
  // the worker socket and on `also` (whose revents the caller then reads), handles the workers'.
  void step(std::span<zmq::pollitem_t> also = {});

  [[nodiscard]] EvaluatorCounters counters() const override;
  [[nodiscard]] std::vector<WorkerRow> workers() const override;
  [[nodiscard]] const DispatcherIncidents& incidents() const { return incidents_; }
  // One log line with every incident count (at the end of a run).
  void log_incidents() const;

 private:
  using Clock = WorkerTable::Clock;

  struct Job {
    std::string owner;
    EvaluationSettings settings;
    std::string model_json;   // what workers are sent
    std::string settings_id;  // its digest
    std::vector<double> genes;
    std::vector<EvaluationTask> tasks;  // their genes point into `genes`
    LeaseBook leases;
  };
  // The job and index of a genome of an open job.
  struct Lease {
    Job* job = nullptr;
    std::size_t index = 0;
  };
  [[nodiscard]] std::optional<Lease> find_lease(std::uint64_t genome_id);
  void forget(JobId job);
  [[nodiscard]] std::size_t queued() const;
  [[nodiscard]] std::size_t pending() const;

  void poll_once(std::chrono::milliseconds timeout, std::span<zmq::pollitem_t> also = {});
  void handle(const std::string& identity, const std::string& payload);
  void on_hello(const std::string& identity, const wire::Hello& hello);
  void on_result(const std::string& identity, const wire::Result& result);
  void on_refused_result(const std::string& identity, WorkerTable::Worker& worker, const Lease& lease,
                         const wire::Result& result, const std::string& why);
  void on_second_opinion(const Lease& lease, const EvaluationResult& value, const std::string& identity);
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
  [[nodiscard]] std::string build_request(const Job& job, std::span<const std::size_t> indices,
                                          bool with_settings) const;

  DispatcherConfig config_;
  const std::atomic<bool>& stop_requested_;
  zmq::socket_t router_;
  WorkerTable workers_;
  std::map<JobId, std::unique_ptr<Job>> jobs_;
  std::unordered_map<std::uint64_t, JobId> job_of_;  // genome id -> its open job
  JobId next_job_ = 1;
  OwnerTurns turns_;                   // whose job the next batch comes from
  std::uint64_t done_in_closed_ = 0;   // evaluations done in jobs taken or cancelled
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
