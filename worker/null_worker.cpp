#include "worker/null_worker.h"

#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#include "common/net/zmq_poll.h"
#include "common/util/logging.h"
#include "worker/master_connection.h"
#include "worker/request_validation.h"
#include "worker/worker_loop.h"

namespace bipedevo {
namespace {

using Clock = std::chrono::steady_clock;

// The costs of --sleep-costs, in microseconds. Throws std::invalid_argument naming the file and
// the line of a value that is not a cost.
std::vector<double> read_costs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--sleep-costs " + path + ": cannot read it");
  std::vector<double> costs;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::size_t used = 0;
    double cost = -1;
    try {
      cost = std::stod(line, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != line.size() || !(cost >= 0 && cost < 1e9)) {
      throw std::invalid_argument("--sleep-costs " + path + " line " + std::to_string(number) +
                                  ": not a cost in microseconds: '" + line + "'");
    }
    costs.push_back(cost);
  }
  if (costs.empty()) throw std::invalid_argument("--sleep-costs " + path + ": no costs in it");
  return costs;
}

// FNV-1a over the genes' bytes: which cost a genome gets, the same on every worker.
std::uint64_t genes_hash(const std::vector<double>& genes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const double gene : genes) {
    unsigned char bytes[sizeof gene];
    std::memcpy(bytes, &gene, sizeof gene);
    for (const unsigned char b : bytes) h = (h ^ b) * 1099511628211ULL;
  }
  return h;
}

// One socket as one emulated core: its genomes in arrival order, the one in hand due at `due`.
struct Core {
  std::deque<std::pair<wire::Result, std::chrono::nanoseconds>> queue;
  std::optional<Clock::time_point> due;
  double busy_seconds = 0;
};

}  // namespace

int run_null_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested) {
  const std::vector<double> costs = config.sleep_costs.empty() ? std::vector<double>{} : read_costs(config.sleep_costs);
  zmq::context_t context;
  const std::string id = process_id();
  std::deque<MasterConnection> connections;  // not movable: a deque never relocates them
  for (int k = 0; k < config.connections; ++k) {
    connections.emplace_back(context, config, id, config.connections > 1 ? ":" + std::to_string(k) : std::string());
  }
  std::vector<Core> cores(connections.size());
  RequestValidator requests;
  std::uint64_t answered = 0;
  const auto started = Clock::now();
  for (MasterConnection& c : connections) c.open();
  while (!stop_requested) {
    if (config.max_runtime_s > 0 && Clock::now() - started > std::chrono::seconds(config.max_runtime_s)) break;
    // Finish what is due, start the next genome of each idle core; wait no longer than the next due.
    auto now = Clock::now();
    auto wait = std::chrono::milliseconds(config.heartbeat_interval_ms / 2);
    for (std::size_t i = 0; i < cores.size(); ++i) {
      Core& core = cores[i];
      std::vector<wire::Result> finished;
      while (!core.queue.empty()) {
        if (!core.due) {
          core.due = now + core.queue.front().second;
          core.busy_seconds += std::chrono::duration<double>(core.queue.front().second).count();
        }
        if (*core.due > now) break;
        finished.push_back(core.queue.front().first);
        core.queue.pop_front();
        core.due.reset();
      }
      if (!finished.empty() && connections[i].is_open()) connections[i].send_results(finished);
      if (core.due) wait = std::min(wait, std::chrono::ceil<std::chrono::milliseconds>(*core.due - now));
    }
    std::vector<zmq::pollitem_t> items;
    std::vector<std::size_t> polled;
    for (std::size_t i = 0; i < connections.size(); ++i) {
      if (!connections[i].is_open()) continue;
      items.push_back({connections[i].socket().handle(), 0, ZMQ_POLLIN, 0});
      polled.push_back(i);
    }
    poll_interruptible(items, wait);
    for (std::size_t p = 0; p < polled.size(); ++p) {
      if (!(items[p].revents & ZMQ_POLLIN)) continue;
      MasterConnection& connection = connections[polled[p]];
      for (const wire::Request& request : connection.drain()) {
        ValidatedRequest validated = requests.validate(request, connection.id());
        std::vector<wire::Result> results = std::move(validated.refused);
        for (const PoolTask& task : validated.tasks) {
          const double mean = std::accumulate(task.genes.begin(), task.genes.end(), 0.0) /
                              static_cast<double>(task.genes.size());
          wire::Result result{.genome_id = task.genome_id, .fitness = mean, .steps = 1, .stop = "fell",
                              .worker_id = connection.id()};
          if (costs.empty()) {
            results.push_back(std::move(result));
          } else {
            const double micros = costs[genes_hash(task.genes) % costs.size()] * config.time_dilation;
            cores[polled[p]].queue.emplace_back(std::move(result),
                                                std::chrono::nanoseconds(static_cast<std::int64_t>(micros * 1000)));
          }
        }
        answered += validated.tasks.size();
        if (!results.empty()) connection.send_results(results);
      }
    }
    now = Clock::now();
    for (MasterConnection& c : connections) c.keep_alive(now, !stop_requested);
  }
  const double busy = std::accumulate(cores.begin(), cores.end(), 0.0,
                                      [](double sum, const Core& core) { return sum + core.busy_seconds; });
  log::get()->info("null-evaluation worker {} stopping after {} answers; busy {:.3f} s of emulated core time over {} sockets",
                   id, answered, busy, connections.size());
  return 0;
}

}  // namespace bipedevo
