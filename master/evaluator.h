// The seam between the GA and whatever scores genomes: an in-process thread pool, or the
// ZeroMQ dispatcher to workers. Results come back in task order, whatever order they arrive in.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "common/sim/evaluation.h"

namespace bipedevo {

struct EvaluationTask {
  std::uint64_t genome_id = 0;
  std::uint32_t generation = 0;
  std::span<const double> genes;
};

// Live figures for the progress socket.
struct EvaluatorCounters {
  std::uint64_t evaluations_done = 0;
  std::uint32_t workers_connected = 0;
  std::uint64_t in_flight = 0;
  std::uint64_t queued = 0;
  bool waiting_for_workers = false;
};

// Thrown by evaluate() when the run was asked to stop (Ctrl-C, SIGTERM) before it finished.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Scores every task; results[i] belongs to tasks[i].
  virtual std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks) = 0;
  [[nodiscard]] virtual EvaluatorCounters counters() const = 0;
};

}  // namespace bipedevo
