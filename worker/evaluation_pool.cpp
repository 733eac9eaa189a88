#include "worker/evaluation_pool.h"

#include <chrono>

#include "common/sim/evaluation.h"

namespace bipedevo {

EvaluationPool::EvaluationPool(zmq::context_t& context, std::string wake_endpoint, int threads,
                               std::string worker_id)
    : context_(context), wake_endpoint_(std::move(wake_endpoint)), worker_id_(std::move(worker_id)) {
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
}

EvaluationPool::~EvaluationPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  ready_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void EvaluationPool::submit(std::vector<PoolTask> tasks) {
  {
    std::lock_guard lock(mutex_);
    for (PoolTask& task : tasks) queue_.push_back(std::move(task));
  }
  ready_.notify_all();
}

std::size_t EvaluationPool::clear_queue() {
  std::lock_guard lock(mutex_);
  const std::size_t dropped = queue_.size();
  queue_.clear();
  return dropped;
}

std::vector<wire::Result> EvaluationPool::take_results() {
  std::vector<wire::Result> results;
  std::lock_guard lock(mutex_);
  results.swap(done_);
  return results;
}

void EvaluationPool::run() {
  zmq::socket_t wake(context_, zmq::socket_type::push);
  wake.set(zmq::sockopt::linger, 0);
  wake.connect(wake_endpoint_);
  for (;;) {
    PoolTask task;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    wire::Result result{.genome_id = task.genome_id, .worker_id = worker_id_};
    const auto started = std::chrono::steady_clock::now();
    try {
      const EvaluationResult r = evaluate_genome(task.genes, *task.settings);
      result.fitness = r.fitness;
      result.steps = static_cast<std::uint32_t>(r.steps);
      result.stop = to_string(r.stop);
      if (r.descriptors) result.descriptors.assign(r.descriptors->begin(), r.descriptors->end());
    } catch (const std::exception& error) {
      result.error = error.what();
    }
    result.eval_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    {
      std::lock_guard lock(mutex_);
      done_.push_back(std::move(result));
    }
    (void)wake.send(zmq::message_t(), zmq::send_flags::dontwait);
  }
}

}  // namespace bipedevo
