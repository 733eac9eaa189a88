// The ZeroMQ evaluator: a ROUTER socket that leases genomes to workers (proto/README.md).
// Workers announce a capacity (their credit window); each gets up to that many requests in
// flight. A worker silent for heartbeat_timeout_ms is dropped and its leases re-queued, so no
// genome is lost; results land by genome id, so their arrival order does not matter.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <zmq.hpp>

#include "common/logging.h"
#include "common/wire_codec.h"
#include "master/evaluator.h"

namespace bipedevo {

// Another socket served by the dispatcher's poll loop (the progress server).
class PollParticipant {
 public:
  virtual ~PollParticipant() = default;
  virtual zmq::socket_t& socket() = 0;
  virtual void on_readable() = 0;
};

struct DispatcherConfig {
  std::string bind = "tcp://127.0.0.1:5555";
  std::string run_id;
  int heartbeat_interval_ms = 1000;
  int heartbeat_timeout_ms = 5000;
  std::string curve_secret_key;  // non-empty: CURVE server (a CurveAuthenticator must exist)
  // Share of results re-evaluated on a different worker before they count (0: none, 1: all).
  // Which genomes are checked depends only on their id and the salt, never on timing.
  double verify_fraction = 0;
  std::uint64_t verify_salt = 0;
  // Admit benchmark workers that answer without simulating (bipedevo-worker --null-evaluation).
  bool allow_null_workers = false;
};

// Counts of everything the dispatcher refused or ignored (logged as they happen).
struct DispatcherIncidents {
  std::uint64_t malformed_messages = 0;
  std::uint64_t unexpected_messages = 0;  // valid but not something a master accepts
  std::uint64_t unknown_workers = 0;      // messages from peers that never said hello
  std::uint64_t late_results = 0;         // for genomes already done or never asked of the sender
  std::uint64_t worker_errors = 0;        // workers that could not evaluate a request
  std::uint64_t workers_lost = 0;         // dropped after the heartbeat timeout
  std::uint64_t redispatched = 0;         // leases re-queued
  std::uint64_t verified = 0;             // results confirmed by a second worker
  std::uint64_t disagreements = 0;        // second opinions that differed (the master then referees)
  std::uint64_t liars_excluded = 0;       // workers excluded for a result that differed from the master's
};

class ZmqDispatcher final : public Evaluator {
 public:
  // Binds at once; throws std::runtime_error naming the endpoint if it cannot (e.g. in use).
  ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, EvaluationSettings settings,
                const std::atomic<bool>& stop_requested);

  // The bound endpoint, with the port the system chose for "tcp://127.0.0.1:*".
  [[nodiscard]] std::string endpoint() const;
  void add_participant(PollParticipant& participant);
  // Serves hellos (and the participants) until `count` workers are connected. Throws Interrupted.
  void wait_for_workers(std::size_t count);

  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks) override;
  [[nodiscard]] EvaluatorCounters counters() const override;
  [[nodiscard]] const DispatcherIncidents& incidents() const { return incidents_; }
  // One log line with every incident count (at the end of a run).
  void log_incidents() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Worker {
    std::string name;
    std::uint32_t capacity = 1;
    std::set<std::uint64_t> leases;
    Clock::time_point last_seen;
    int refused_results = 0;
    bool settings_sent = false;  // this connection has the settings text (requests name its digest)
    bool hungry = false;         // in hungry_
  };

  void poll_once(std::chrono::milliseconds timeout);
  void handle(const std::string& identity, const std::string& payload);
  void on_result(const std::string& identity, Worker& worker, const wire::Result& result);
  void dispatch();
  // Queues the worker for more work if it has free credit and is not queued yet.
  void mark_hungry(const std::string& identity, Worker& worker);
  // The next genome (index into tasks_) this worker may take: a second opinion it did not give
  // the first of, else the front of the queue; tasks_.size() when there is none.
  std::size_t next_for(const std::string& identity);
  void housekeeping();
  void drop_worker(const std::string& identity, const char* why);
  void accept(std::size_t index, const EvaluationResult& value, const std::string& identity);
  void referee(std::size_t index, const EvaluationResult& first, const std::string& first_by,
               const EvaluationResult& second, const std::string& second_by);
  [[nodiscard]] bool sampled_for_verification(std::uint64_t genome_id) const;
  bool send(const std::string& identity, const wire::Message& message);
  [[nodiscard]] std::string build_request(std::span<const std::size_t> indices, bool with_settings) const;

  DispatcherConfig config_;
  EvaluationSettings settings_;
  std::string model_json_;
  std::string settings_id_;  // digest of model_json_
  const std::atomic<bool>& stop_requested_;
  zmq::socket_t router_;
  std::vector<PollParticipant*> participants_;
  std::map<std::string, Worker> workers_;
  std::deque<std::string> hungry_;  // workers with free credit, served round-robin
  Clock::time_point last_heartbeat_ = Clock::now();
  Clock::time_point last_silence_check_ = Clock::now();
  Clock::time_point last_waiting_log_{};

  // The batch being evaluated.
  std::span<const EvaluationTask> tasks_;
  std::vector<std::optional<EvaluationResult>> results_;
  std::unordered_map<std::uint64_t, std::size_t> index_of_;
  std::unordered_map<std::uint64_t, std::vector<std::string>> asked_;  // genome -> workers sent it
  std::deque<std::size_t> queue_;
  std::size_t pending_ = 0;
  // Verification: a first result held until a different worker confirms it.
  struct Provisional {
    EvaluationResult value;
    std::string by;
  };
  std::vector<std::optional<Provisional>> provisional_;
  std::vector<std::string> result_by_;  // who produced each final result (to undo a liar's)
  std::deque<std::size_t> verify_queue_;
  std::set<std::string> banned_names_;

  std::uint64_t done_ = 0;
  DispatcherIncidents incidents_;
  log::Throttle throttle_;  // per-message refusal logs
};

}  // namespace bipedevo
