#include "master/local_evaluator.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace bipedevo {

LocalEvaluator::LocalEvaluator(int threads, const std::atomic<bool>* stop_requested)
    : threads_(std::max(1, threads)), stop_requested_(stop_requested) {}

std::vector<EvaluationResult> LocalEvaluator::evaluate(std::span<const EvaluationTask> tasks,
                                                       const EvaluationSettings& settings) {
  settings.model.validate();
  std::vector<EvaluationResult> results(tasks.size());
  std::atomic<std::size_t> next{0};
  auto stopped = [&] { return stop_requested_ != nullptr && stop_requested_->load(); };
  auto work = [&] {
    for (std::size_t i = next++; i < tasks.size() && !stopped(); i = next++) {
      const auto started = std::chrono::steady_clock::now();
      results[i] = evaluate_genome(tasks[i].genes, settings);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      {
        const std::lock_guard lock(times_mutex_);
        times_.add(seconds);
      }
      ++done_;
    }
  };
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work);
  work();
  pool.clear();  // joins
  if (stopped()) throw Interrupted();
  return results;
}

EvaluatorCounters LocalEvaluator::counters() const {
  const std::lock_guard lock(times_mutex_);
  return EvaluatorCounters{.evaluations_done = done_.load(), .workers_connected = static_cast<std::uint32_t>(threads_),
                           .times = times_};
}

}  // namespace bipedevo
