#include "master/local_evaluator.h"

#include <algorithm>
#include <chrono>

namespace bipedevo {

LocalEvaluator::LocalEvaluator(int threads, const std::atomic<bool>* stop_requested)
    : stop_requested_(stop_requested), threads_(std::max(1, threads)) {
  for (int t = 0; t < threads_; ++t) pool_.emplace_back([this] { work(); });
}

LocalEvaluator::~LocalEvaluator() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  pool_.clear();  // joins
}

void LocalEvaluator::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    Job* job = nullptr;
    work_ready_.wait(lock, [&] {
      if (stopping_) return true;
      for (auto& [id, open] : jobs_) {
        if (open.next < open.genes.size()) {
          job = &open;
          return true;
        }
      }
      return false;
    });
    if (stopping_) return;
    const std::size_t index = job->next++;
    if (stopped()) {  // leave the rest untouched: wait_finished throws Interrupted
      job->next = job->genes.size();
      job_done_.notify_all();
      continue;
    }
    lock.unlock();
    const auto started = std::chrono::steady_clock::now();
    // std::map keeps the job where it is while it is open; take() waits for it to be done.
    EvaluationResult result = evaluate_genome(job->genes[index], job->settings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    lock.lock();
    job->results[index] = std::move(result);
    times_.add(seconds);
    ++done_;
    if (++job->done == job->genes.size()) job_done_.notify_all();
  }
}

LocalEvaluator::JobId LocalEvaluator::submit(std::span<const EvaluationTask> tasks, const EvaluationSettings& settings,
                                             const std::string&) {
  settings.model.validate();
  Job job{.settings = settings, .results = std::vector<EvaluationResult>(tasks.size())};
  job.genes.reserve(tasks.size());
  for (const EvaluationTask& task : tasks) job.genes.emplace_back(task.genes.begin(), task.genes.end());
  JobId id = 0;
  {
    const std::lock_guard lock(mutex_);
    id = next_job_++;
    jobs_.emplace(id, std::move(job));
  }
  work_ready_.notify_all();
  return id;
}

std::vector<LocalEvaluator::JobId> LocalEvaluator::wait_finished(std::span<const JobId> jobs) {
  std::unique_lock lock(mutex_);
  std::vector<JobId> done;
  for (;;) {
    for (const JobId id : jobs) {
      const auto it = jobs_.find(id);
      if (it != jobs_.end() && it->second.done == it->second.genes.size()) done.push_back(id);
    }
    if (!done.empty()) return done;
    if (stopped()) {
      // The open jobs are dropped (threads finish the genome in hand; the jobs stay until the
      // evaluator goes, so nothing they write to is freed under them).
      for (auto& [id, job] : jobs_) job.next = job.genes.size();
      throw Interrupted();
    }
    job_done_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

std::vector<EvaluationResult> LocalEvaluator::take(JobId id) {
  const std::lock_guard lock(mutex_);
  auto node = jobs_.extract(id);
  if (node.empty() || node.mapped().done != node.mapped().genes.size()) {
    throw std::logic_error("LocalEvaluator::take: job " + std::to_string(id) + " is not finished");
  }
  return std::move(node.mapped().results);
}

std::vector<EvaluationResult> LocalEvaluator::evaluate(std::span<const EvaluationTask> tasks,
                                                       const EvaluationSettings& settings) {
  const JobId job = submit(tasks, settings);
  wait_finished(std::span(&job, 1));
  return take(job);
}

EvaluatorCounters LocalEvaluator::counters() const {
  const std::lock_guard lock(mutex_);
  return EvaluatorCounters{.evaluations_done = done_, .workers_connected = static_cast<std::uint32_t>(threads_),
                           .times = times_};
}

}  // namespace bipedevo
