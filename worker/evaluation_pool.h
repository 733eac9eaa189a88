// N evaluation threads fed from one queue; each result is sent, encoded, to an inproc PULL
// socket that the worker loop polls beside its DEALER (ZeroMQ sockets stay in one thread each).
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "common/genome.h"
#include "common/model_config.h"

namespace bipedevo {

struct PoolTask {
  std::uint64_t genome_id = 0;
  Controller controller = Controller::kDecoupled;
  std::vector<double> genes;
  int steps = 0;
  ModelConfig model;
};

class EvaluationPool {
 public:
  // Threads connect PUSH sockets to `results_endpoint` (an inproc endpoint already bound).
  EvaluationPool(zmq::context_t& context, std::string results_endpoint, int threads, std::string worker_id);
  ~EvaluationPool();
  EvaluationPool(const EvaluationPool&) = delete;
  EvaluationPool& operator=(const EvaluationPool&) = delete;

  void submit(PoolTask task);
  // Drops tasks not yet started (the master will re-send what it still needs).
  void clear_queue();
  [[nodiscard]] std::size_t queued() const;

 private:
  void run(int index);

  zmq::context_t& context_;
  std::string results_endpoint_;
  std::string worker_id_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<PoolTask> queue_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace bipedevo
