#include "worker/evaluation_pool.h"

#include <chrono>

#include "common/evaluation.h"
#include "common/logging.h"
#include "common/wire_codec.h"

namespace bipedevo {

EvaluationPool::EvaluationPool(zmq::context_t& context, std::string results_endpoint, int threads,
                               std::string worker_id)
    : context_(context), results_endpoint_(std::move(results_endpoint)), worker_id_(std::move(worker_id)) {
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this, i] { run(i); });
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

void EvaluationPool::submit(PoolTask task) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(task));
  }
  ready_.notify_one();
}

void EvaluationPool::clear_queue() {
  std::lock_guard lock(mutex_);
  queue_.clear();
}

std::size_t EvaluationPool::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void EvaluationPool::run(int /*index*/) {
  zmq::socket_t push(context_, zmq::socket_type::push);
  push.set(zmq::sockopt::linger, 0);
  push.connect(results_endpoint_);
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
      const EvaluationResult r = evaluate_genome(task.genes, task.controller, task.model, task.steps);
      result.fitness = r.fitness;
      result.steps = static_cast<std::uint32_t>(r.steps);
      result.stop = to_string(r.stop);
    } catch (const std::exception& error) {
      result.error = error.what();
    }
    result.eval_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    push.send(zmq::buffer(wire::encode(result)), zmq::send_flags::none);
  }
}

}  // namespace bipedevo
