// Evaluates in this process on a few threads: for tests, benchmarks and single-machine runs
// without workers.
#pragma once

#include <atomic>

#include "master/evaluator.h"

namespace bipedevo {

class LocalEvaluator final : public Evaluator {
 public:
  LocalEvaluator(EvaluationSettings settings, int threads);
  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks) override;
  [[nodiscard]] EvaluatorCounters counters() const override;

 private:
  EvaluationSettings settings_;
  int threads_;
  std::atomic<std::uint64_t> done_{0};
};

}  // namespace bipedevo
