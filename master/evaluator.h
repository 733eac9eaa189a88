// The seam between the GA and whatever scores genomes: an in-process thread pool, or the
// ZeroMQ dispatcher to workers. Results come back in task order, whatever order they arrive in.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <span>
#include <stdexcept>
#include <vector>

#include "common/net/wire_codec.h"
#include "common/sim/evaluation.h"

namespace bipedevo {

struct EvaluationTask {
  std::uint64_t genome_id = 0;
  std::uint32_t generation = 0;
  std::span<const double> genes;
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

// How long evaluations took (seconds, as the evaluating process measured them), in fixed
// buckets: buckets[i] counts times <= kBounds[i] (and > the bound before); `over` the rest.
struct EvaluationTimes {
  static constexpr std::array<double, 11> kBounds{0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5};
  std::array<std::uint64_t, kBounds.size()> buckets{};
  std::uint64_t over = 0;
  std::uint64_t count = 0;
  double sum = 0;
  void add(double seconds);
};

// One connected worker, for the dashboard: the status socket's row as it is.
using WorkerRow = wire::WorkerSummary;

// Live figures for the progress socket, the dashboard and /metrics.
struct EvaluatorCounters {
  std::uint64_t evaluations_done = 0;
  std::uint32_t workers_connected = 0;
  std::uint64_t in_flight = 0;
  std::uint64_t queued = 0;
  bool waiting_for_workers = false;
  DispatcherIncidents incidents;
  EvaluationTimes times;
};

// Thrown by evaluate() when the run was asked to stop (Ctrl-C, SIGTERM) before it finished.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

class Evaluator {
 public:
  using JobId = std::uint64_t;
  virtual ~Evaluator() = default;
  // Scores every task under `settings`; results[i] belongs to tasks[i].
  virtual std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks,
                                                 const EvaluationSettings& settings) = 0;
  // Several batches at once (islands): submit() queues `tasks` (their genes are copied) under
  // `settings` for `owner` and returns at once; genome ids must be unique among the open jobs
  // (std::invalid_argument otherwise). wait_finished() blocks until at least one of `jobs` is
  // finished and returns those that are, in the order given (throws Interrupted on a stop);
  // take() returns a finished job's results in task order and forgets the job.
  virtual JobId submit(std::span<const EvaluationTask> tasks, const EvaluationSettings& settings,
                       const std::string& owner) = 0;
  virtual std::vector<JobId> wait_finished(std::span<const JobId> jobs) = 0;
  virtual std::vector<EvaluationResult> take(JobId job) = 0;
  // Safe to call from any thread while evaluate() runs (the status and metrics threads do).
  [[nodiscard]] virtual EvaluatorCounters counters() const = 0;
  [[nodiscard]] virtual std::vector<WorkerRow> workers() const { return {}; }
};

}  // namespace bipedevo
