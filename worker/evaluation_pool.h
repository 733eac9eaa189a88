// N evaluation threads fed from one queue. Finished results wait in the pool; each one also
// sends an empty wake-up message to an inproc PULL socket that the worker loop polls beside its
// DEALER (ZeroMQ sockets stay in one thread each), and the loop takes them all at once.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "common/sim/evaluation.h"
#include "common/net/wire_codec.h"

namespace bipedevo {

// One genome of a request, with the settings the request shares.
struct PoolTask {
  std::uint64_t genome_id = 0;
  std::vector<double> genes;
  std::shared_ptr<const EvaluationSettings> settings;
};

class EvaluationPool {
 public:
  // Threads connect PUSH sockets to `wake_endpoint` (an inproc endpoint already bound).
  EvaluationPool(zmq::context_t& context, std::string wake_endpoint, int threads, std::string worker_id);
  ~EvaluationPool();
  EvaluationPool(const EvaluationPool&) = delete;
  EvaluationPool& operator=(const EvaluationPool&) = delete;

  void submit(std::vector<PoolTask> tasks);
  // Drops tasks not yet started (the master will re-send what it still needs).
  std::size_t clear_queue();  // returns how many queued tasks it dropped
  // The results finished since the last call.
  [[nodiscard]] std::vector<wire::Result> take_results();

 private:
  void run();

  zmq::context_t& context_;
  std::string wake_endpoint_;
  std::string worker_id_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<PoolTask> queue_;
  std::vector<wire::Result> done_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace bipedevo
