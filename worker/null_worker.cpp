#include "worker/null_worker.h"

#include <chrono>
#include <deque>
#include <numeric>
#include <vector>

#include "common/net/zmq_poll.h"
#include "common/util/logging.h"
#include "worker/master_connection.h"
#include "worker/request_validation.h"
#include "worker/worker_loop.h"

namespace bipedevo {

int run_null_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested) {
  using Clock = std::chrono::steady_clock;
  zmq::context_t context;
  const std::string id = process_id();
  std::deque<MasterConnection> connections;  // not movable: a deque never relocates them
  for (int k = 0; k < config.connections; ++k) {
    connections.emplace_back(context, config, id, config.connections > 1 ? ":" + std::to_string(k) : std::string());
  }
  RequestValidator requests;
  std::uint64_t answered = 0;
  const auto started = Clock::now();
  for (MasterConnection& c : connections) c.open();
  while (!stop_requested) {
    if (config.max_runtime_s > 0 && Clock::now() - started > std::chrono::seconds(config.max_runtime_s)) break;
    std::vector<zmq::pollitem_t> items;
    std::vector<MasterConnection*> polled;
    for (MasterConnection& c : connections) {
      if (!c.is_open()) continue;
      items.push_back({c.socket().handle(), 0, ZMQ_POLLIN, 0});
      polled.push_back(&c);
    }
    poll_interruptible(items, std::chrono::milliseconds(config.heartbeat_interval_ms / 2));
    for (std::size_t i = 0; i < polled.size(); ++i) {
      if (!(items[i].revents & ZMQ_POLLIN)) continue;
      for (const wire::Request& request : polled[i]->drain()) {
        ValidatedRequest validated = requests.validate(request, polled[i]->id());
        std::vector<wire::Result> results = std::move(validated.refused);
        for (const PoolTask& task : validated.tasks) {
          const double mean = std::accumulate(task.genes.begin(), task.genes.end(), 0.0) /
                              static_cast<double>(task.genes.size());
          results.push_back(wire::Result{.genome_id = task.genome_id, .fitness = mean, .steps = 1, .stop = "fell",
                                         .worker_id = polled[i]->id()});
        }
        answered += validated.tasks.size();
        polled[i]->send_results(results);
      }
    }
    const auto now = Clock::now();
    for (MasterConnection& c : connections) c.keep_alive(now, !stop_requested);
  }
  log::get()->info("null-evaluation worker {} stopping after {} answers", id, answered);
  return 0;
}

}  // namespace bipedevo
