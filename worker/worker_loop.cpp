#include "worker/worker_loop.h"

#include <unistd.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/curve.h"
#include "common/logging.h"
#include "common/zmq_poll.h"
#include "common/wire_codec.h"
#include "worker/evaluation_pool.h"
#include "worker/request_validation.h"

namespace bipedevo {
namespace {

using Clock = std::chrono::steady_clock;

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown-host";
  return name;
}

class WorkerLoop {
 public:
  WorkerLoop(const WorkerConfig& config, const std::atomic<bool>& stop)
      : config_(config),
        stop_(stop),
        results_(context_, zmq::socket_type::pull),
        results_endpoint_("inproc://bipedevo-results"),
        worker_id_(host_name() + ":" + std::to_string(::getpid())) {
    results_.bind(results_endpoint_);
    pool_.emplace(context_, results_endpoint_, config.threads, worker_id_);
  }

  int run() {
    const auto started = Clock::now();
    connect();
    int backoff_ms = config_.reconnect_min_ms;
    while (!stop_) {
      if (config_.max_runtime_s > 0 && Clock::now() - started > std::chrono::seconds(config_.max_runtime_s)) {
        log::get()->info("max runtime reached; exiting");
        break;
      }
      std::vector<zmq::pollitem_t> items{{dealer_->handle(), 0, ZMQ_POLLIN, 0}, {results_.handle(), 0, ZMQ_POLLIN, 0}};
      poll_interruptible(items, std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
      if (items[0].revents & ZMQ_POLLIN) {
        drain_master();
        backoff_ms = config_.reconnect_min_ms;
      }
      if (items[1].revents & ZMQ_POLLIN) forward_results();
      const auto now = Clock::now();
      if (now - last_heartbeat_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms)) {
        send(wire::Heartbeat{connection_id_});
        last_heartbeat_ = now;
      }
      if (now - last_heard_ > std::chrono::milliseconds(config_.heartbeat_timeout_ms)) {
        log::get()->warn("master silent for {} ms; reconnecting in {} ms", config_.heartbeat_timeout_ms, backoff_ms);
        dealer_.reset();
        pool_->clear_queue();
        sleep_interruptibly(backoff_ms);
        backoff_ms = std::min(2 * backoff_ms, config_.reconnect_max_ms);
        if (!stop_) connect();
      }
    }
    log::get()->info("worker {} stopping after {} evaluations", worker_id_, evaluations_);
    return 0;
  }

 private:
  void connect() {
    ++connections_;
    connection_id_ = worker_id_ + ":" + std::to_string(connections_);
    dealer_.emplace(context_, zmq::socket_type::dealer);
    dealer_->set(zmq::sockopt::linger, 0);
    dealer_->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(1 << 20));
    if (!config_.curve_server_key.empty()) {
      make_curve_client(*dealer_, read_curve_key(config_.curve_server_key), read_curve_key(config_.curve_secret_key));
    }
    dealer_->connect(config_.connect);
    say_hello();
    last_heard_ = Clock::now();
    last_heartbeat_ = Clock::now();
    log::get()->info("connecting to {} as {}", config_.connect, connection_id_);
  }

  void say_hello() {
    send(wire::Hello{.worker_id = connection_id_,
                     .build = std::string("bipedevo ") + BIPEDEVO_VERSION,
                     .capacity = static_cast<std::uint32_t>(config_.threads * config_.window_per_thread),
                     .threads = static_cast<std::uint32_t>(config_.threads)});
  }

  void send(const wire::Message& message) {
    if (!dealer_) return;
    // A full pipe means the master is not reading: heartbeats then are pointless, results are
    // re-sent by the master's re-dispatch, so a dropped send loses nothing.
    (void)dealer_->send(zmq::buffer(wire::encode(message)), zmq::send_flags::dontwait);
  }

  void drain_master() {
    for (;;) {
      zmq::message_t message;
      if (!dealer_->recv(message, zmq::recv_flags::dontwait)) return;
      last_heard_ = Clock::now();
      const wire::Decoded decoded = wire::decode(message.to_string_view());
      if (!decoded.message) {
        if (throttle_.allow()) log::get()->warn("refused a message from the master: {}", decoded.error);
        continue;
      }
      if (const auto* request = std::get_if<wire::Request>(&*decoded.message)) {
        accept(*request);
      } else if (const auto* reject = std::get_if<wire::Reject>(&*decoded.message)) {
        log::get()->info("master says: {}; saying hello again", reject->reason);
        say_hello();
      } else if (!std::holds_alternative<wire::Heartbeat>(*decoded.message)) {
        if (throttle_.allow()) log::get()->warn("ignored an unexpected {} from the master", wire::kind(*decoded.message));
      }
    }
  }

  // Validates a request before any work; a bad one is answered with an error result.
  void accept(const wire::Request& request) {
    PoolTask task;
    try {
      task = requests_.validate(request);
    } catch (const std::exception& error) {
      if (throttle_.allow()) log::get()->warn("refused request for genome {}: {}", request.genome_id, error.what());
      send(wire::Result{.genome_id = request.genome_id, .worker_id = connection_id_,
                        .error = std::string("bad request: ") + error.what()});
      return;
    }
    pool_->submit(std::move(task));
  }

  void forward_results() {
    for (;;) {
      zmq::message_t message;
      if (!results_.recv(message, zmq::recv_flags::dontwait)) return;
      ++evaluations_;
      if (dealer_) (void)dealer_->send(message, zmq::send_flags::dontwait);
    }
  }

  void sleep_interruptibly(int ms) {
    const auto until = Clock::now() + std::chrono::milliseconds(ms);
    while (!stop_ && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  const WorkerConfig& config_;
  const std::atomic<bool>& stop_;
  zmq::context_t context_;
  zmq::socket_t results_;
  std::string results_endpoint_;
  std::string worker_id_;
  std::string connection_id_;
  std::optional<zmq::socket_t> dealer_;
  std::optional<EvaluationPool> pool_;  // after the context: joined before it closes
  RequestValidator requests_;
  log::Throttle throttle_;
  Clock::time_point last_heard_ = Clock::now();
  Clock::time_point last_heartbeat_ = Clock::now();
  int connections_ = 0;
  std::uint64_t evaluations_ = 0;
};

}  // namespace

void WorkerConfig::validate() const {
  if (connect.empty()) throw std::invalid_argument("--connect must name the master's endpoint");
  if (threads < 1 || threads > 1024) throw std::invalid_argument("--threads must be in [1, 1024], got " + std::to_string(threads));
  if (window_per_thread < 1 || window_per_thread > 64) {
    throw std::invalid_argument("--window must be in [1, 64], got " + std::to_string(window_per_thread));
  }
  if (heartbeat_interval_ms < 10 || heartbeat_timeout_ms < 2 * heartbeat_interval_ms) {
    throw std::invalid_argument("heartbeat interval must be >= 10 ms and the timeout at least twice it");
  }
  if (curve_server_key.empty() != curve_secret_key.empty()) {
    throw std::invalid_argument("CURVE needs both --curve-server-key FILE and --curve-secret-key FILE");
  }
  if (!curve_server_key.empty()) {
    read_curve_key(curve_server_key);  // names a missing or malformed key file now, not later
    read_curve_key(curve_secret_key);
  }
  if (reconnect_min_ms < 1 || reconnect_max_ms < reconnect_min_ms) {
    throw std::invalid_argument("reconnect back-off must satisfy 1 <= min <= max");
  }
}

int run_worker(const WorkerConfig& config, const std::atomic<bool>& stop_requested) {
  WorkerLoop loop(config, stop_requested);
  return loop.run();
}

}  // namespace bipedevo
