// Evaluates in this process on a few threads: for tests, benchmarks and single-machine runs
// without workers. The threads live as long as the evaluator and take the open jobs' genomes in
// the order the jobs were submitted.
#pragma once

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "master/evaluator.h"

namespace bipedevo {

class LocalEvaluator final : public Evaluator {
 public:
  // Stops (throws Interrupted) soon after `stop_requested` becomes true, if given.
  explicit LocalEvaluator(int threads, const std::atomic<bool>* stop_requested = nullptr);
  ~LocalEvaluator() override;
  LocalEvaluator(const LocalEvaluator&) = delete;
  LocalEvaluator& operator=(const LocalEvaluator&) = delete;

  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks,
                                         const EvaluationSettings& settings) override;
  JobId submit(std::span<const EvaluationTask> tasks, const EvaluationSettings& settings,
               const std::string& owner = "") override;
  std::vector<JobId> wait_finished(std::span<const JobId> jobs) override;
  std::vector<EvaluationResult> take(JobId job) override;
  [[nodiscard]] EvaluatorCounters counters() const override;

 private:
  struct Job {
    EvaluationSettings settings;
    std::vector<std::vector<double>> genes;
    std::vector<EvaluationResult> results;
    std::size_t next = 0;  // the first genome no thread has taken
    std::size_t done = 0;
  };
  void work();
  [[nodiscard]] bool stopped() const { return stop_requested_ != nullptr && stop_requested_->load(); }

  const std::atomic<bool>* stop_requested_;
  int threads_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_;  // a genome to take, or stopping
  std::condition_variable job_done_;
  std::map<JobId, Job> jobs_;  // by id: submission order
  JobId next_job_ = 1;
  bool stopping_ = false;
  std::uint64_t done_ = 0;
  EvaluationTimes times_;
  std::vector<std::jthread> pool_;  // last: joined before the rest goes
};

}  // namespace bipedevo
