// Evaluates in this process on a few threads: for tests, benchmarks and single-machine runs
// without workers.
#pragma once

#include <atomic>
#include <mutex>

#include "master/evaluator.h"

namespace bipedevo {

class LocalEvaluator final : public Evaluator {
 public:
  // Stops (throws Interrupted) soon after `stop_requested` becomes true, if given.
  explicit LocalEvaluator(int threads, const std::atomic<bool>* stop_requested = nullptr);
  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks,
                                         const EvaluationSettings& settings) override;
  [[nodiscard]] EvaluatorCounters counters() const override;

 private:
  int threads_;
  const std::atomic<bool>* stop_requested_;
  std::atomic<std::uint64_t> done_{0};
  mutable std::mutex times_mutex_;
  EvaluationTimes times_;
};

}  // namespace bipedevo
