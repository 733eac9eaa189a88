#include "worker/worker_loop.h"

#include <unistd.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include <zmq.hpp>

#include "common/net/curve.h"
#include "common/sim/ode_handle.h"
#include "common/util/logging.h"
#include "common/net/wire_codec.h"
#include "common/net/zmq_poll.h"
#include "worker/evaluation_pool.h"
#include "worker/master_connection.h"
#include "worker/null_worker.h"
#include "worker/request_validation.h"

namespace bipedevo {
namespace {

using Clock = std::chrono::steady_clock;

// The worker: one connection to the master, an evaluation pool of N threads behind it.
class WorkerLoop {
 public:
  WorkerLoop(const WorkerConfig& config, const std::atomic<bool>& stop)
      : config_(config),
        stop_(stop),
        wake_(context_, zmq::socket_type::pull),
        master_(context_, config, process_id(), "") {
    wake_.bind(kWakeEndpoint);
    pool_.emplace(context_, kWakeEndpoint, config.threads, process_id());
  }

  int run() {
    const auto started = Clock::now();
    master_.open();
    while (!stop_) {
      if (config_.max_runtime_s > 0 && Clock::now() - started > std::chrono::seconds(config_.max_runtime_s)) {
        log::get()->info("max runtime reached; exiting");
        break;
      }
      std::vector<zmq::pollitem_t> items{{wake_.handle(), 0, ZMQ_POLLIN, 0}};
      if (master_.is_open()) items.push_back({master_.socket().handle(), 0, ZMQ_POLLIN, 0});
      poll_interruptible(items, std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
      if (items[0].revents & ZMQ_POLLIN) forward_results();
      if (items.size() > 1 && (items[1].revents & ZMQ_POLLIN)) {
        for (const wire::Request& request : master_.drain()) accept(request);
      }
      if (master_.keep_alive(Clock::now(), !stop_)) {
        const std::size_t dropped = pool_->clear_queue();
        if (dropped > 0) log::get()->info("dropped {} queued evaluation(s) of the closed connection", dropped);
      }
    }
    log::get()->info("worker {} stopping after {} evaluations", process_id(), evaluations_);
    log_ode_message_count();
    return 0;
  }

 private:
  static constexpr const char* kWakeEndpoint = "inproc://bipedevo-results";

  // Validates a request before any work; what is bad is answered with error results.
  void accept(const wire::Request& request) {
    ValidatedRequest validated = requests_.validate(request, master_.id());
    if (!validated.refused.empty()) {
      if (throttle_.allow()) {
        log::get()->warn("refused {} genome(s) of a request, e.g. genome {}: {}", validated.refused.size(),
                         validated.refused.front().genome_id, validated.refused.front().error);
      }
      master_.send_results(validated.refused);
    }
    if (!validated.tasks.empty()) pool_->submit(std::move(validated.tasks));
  }

  void forward_results() {
    for (;;) {
      zmq::message_t wake;
      if (!wake_.recv(wake, zmq::recv_flags::dontwait)) break;
    }
    std::vector<wire::Result> results = pool_->take_results();
    evaluations_ += results.size();
    if (!results.empty() && !master_.is_open()) {
      // The master re-sends what it leased to a connection it stopped hearing from.
      log::get()->info("discarded {} result(s) finished while disconnected from the master", results.size());
      return;
    }
    master_.send_results(results);
  }

  const WorkerConfig& config_;
  const std::atomic<bool>& stop_;
  zmq::context_t context_;
  zmq::socket_t wake_;
  MasterConnection master_;
  std::optional<EvaluationPool> pool_;  // after the context: joined before it closes
  RequestValidator requests_;
  log::Throttle throttle_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace

std::string process_id() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown-host:" + std::to_string(::getpid());
  return std::string(name) + ":" + std::to_string(::getpid());
}

int run_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested) {
  if (!config.curve_server_key.empty()) {
    read_curve_key(config.curve_server_key);  // names a missing or malformed key file now, not later
    read_curve_key(config.curve_secret_key);
  }
  if (config.null_evaluation) return run_null_worker(config, stop_requested);
  WorkerLoop loop(config, stop_requested);
  return loop.run();
}

}  // namespace bipedevo
