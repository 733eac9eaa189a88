#include "worker/worker_loop.h"

#include <unistd.h>

#include <chrono>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include <zmq.hpp>

#include "common/net/curve.h"
#include "common/util/logging.h"
#include "common/net/wire_codec.h"
#include "common/net/zmq_poll.h"
#include "worker/evaluation_pool.h"
#include "worker/request_validation.h"

namespace bipedevo {
namespace {

using Clock = std::chrono::steady_clock;

// Results per message: a batch stays far below the codec's size limit even with long errors.
constexpr std::size_t kResultsPerMessage = 12;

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
        wake_(context_, zmq::socket_type::pull),
        worker_id_(host_name() + ":" + std::to_string(::getpid())) {
    wake_.bind(kWakeEndpoint);
    if (!config.null_evaluation) pool_.emplace(context_, kWakeEndpoint, config.threads, worker_id_);
    connections_.resize(static_cast<std::size_t>(config.connections));
    for (std::size_t i = 0; i < connections_.size(); ++i) {
      connections_[i].slot = config.connections > 1 ? ":" + std::to_string(i) : std::string();
    }
  }

  int run() {
    const auto started = Clock::now();
    for (Connection& c : connections_) connect(c);
    while (!stop_) {
      if (config_.max_runtime_s > 0 && Clock::now() - started > std::chrono::seconds(config_.max_runtime_s)) {
        log::get()->info("max runtime reached; exiting");
        break;
      }
      std::vector<zmq::pollitem_t> items{{wake_.handle(), 0, ZMQ_POLLIN, 0}};
      std::vector<Connection*> polled;
      for (Connection& c : connections_) {
        if (!c.dealer) continue;
        items.push_back({c.dealer->handle(), 0, ZMQ_POLLIN, 0});
        polled.push_back(&c);
      }
      poll_interruptible(items, std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
      if (items[0].revents & ZMQ_POLLIN) forward_results();
      for (std::size_t i = 0; i < polled.size(); ++i) {
        if (items[i + 1].revents & ZMQ_POLLIN) drain_master(*polled[i]);
      }
      const auto now = Clock::now();
      for (Connection& c : connections_) keep_alive(c, now);
    }
    log::get()->info("worker {} stopping after {} evaluations", worker_id_, evaluations_);
    return 0;
  }

 private:
  static constexpr const char* kWakeEndpoint = "inproc://bipedevo-results";

  struct Connection {
    std::string slot;  // ":k" when this process holds several connections
    std::string id;
    std::optional<zmq::socket_t> dealer;
    int count = 0;
    int backoff_ms = 0;
    Clock::time_point reconnect_at{};
    Clock::time_point last_heard{};
    Clock::time_point last_heartbeat{};
  };

  void connect(Connection& c) {
    ++c.count;
    c.id = worker_id_ + c.slot + ":" + std::to_string(c.count);
    c.dealer.emplace(context_, zmq::socket_type::dealer);
    c.dealer->set(zmq::sockopt::linger, 0);
    c.dealer->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(1 << 20));
    if (!config_.curve_server_key.empty()) {
      make_curve_client(*c.dealer, read_curve_key(config_.curve_server_key), read_curve_key(config_.curve_secret_key));
    }
    try {
      c.dealer->connect(config_.connect);
    } catch (const zmq::error_t& error) {
      throw std::invalid_argument("cannot connect to \"" + config_.connect + "\": " + error.what() +
                                  " (an endpoint is tcp://HOST:PORT or ipc://PATH)");
    }
    say_hello(c);
    c.last_heard = c.last_heartbeat = Clock::now();
    if (c.backoff_ms == 0) c.backoff_ms = config_.reconnect_min_ms;
    if (connections_.size() == 1 || c.count > 1) log::get()->info("connecting to {} as {}", config_.connect, c.id);
  }

  void keep_alive(Connection& c, Clock::time_point now) {
    if (!c.dealer) {
      if (!stop_ && now >= c.reconnect_at) connect(c);
      return;
    }
    if (now - c.last_heartbeat >= std::chrono::milliseconds(config_.heartbeat_interval_ms)) {
      send(c, wire::Heartbeat{c.id});
      c.last_heartbeat = now;
    }
    if (now - c.last_heard > std::chrono::milliseconds(config_.heartbeat_timeout_ms)) {
      log::get()->warn("master silent for {} ms; reconnecting in {} ms", config_.heartbeat_timeout_ms, c.backoff_ms);
      c.dealer.reset();
      const std::size_t dropped = pool_ ? pool_->clear_queue() : 0;
      if (dropped > 0) log::get()->info("dropped {} queued evaluation(s) of the closed connection", dropped);
      c.reconnect_at = now + std::chrono::milliseconds(c.backoff_ms);
      c.backoff_ms = std::min(2 * c.backoff_ms, config_.reconnect_max_ms);
    }
  }

  void say_hello(Connection& c) {
    send(c, wire::Hello{.worker_id = c.id,
                        .build = std::string("bipedevo ") + BIPEDEVO_VERSION,
                        .capacity = static_cast<std::uint32_t>(config_.threads * config_.window_per_thread),
                        .threads = static_cast<std::uint32_t>(config_.threads),
                        .null_evaluation = config_.null_evaluation});
  }

  void send(Connection& c, const wire::Message& message) {
    if (!c.dealer) return;
    // A full pipe means the master is not reading: heartbeats then are pointless, results are
    // re-sent by the master's re-dispatch, so a dropped send loses nothing.
    (void)c.dealer->send(zmq::buffer(wire::encode(message)), zmq::send_flags::dontwait);
  }

  void send_results(Connection& c, std::vector<wire::Result>& results) {
    for (std::size_t first = 0; first < results.size(); first += kResultsPerMessage) {
      const std::size_t last = std::min(results.size(), first + kResultsPerMessage);
      if (last - first == 1) {
        send(c, results[first]);
      } else {
        send(c, wire::ResultBatch{{std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>(first)),
                                   std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>(last))}});
      }
    }
  }

  void drain_master(Connection& c) {
    for (;;) {
      zmq::message_t message;
      if (!c.dealer->recv(message, zmq::recv_flags::dontwait)) return;
      c.last_heard = Clock::now();
      c.backoff_ms = config_.reconnect_min_ms;
      const wire::Decoded decoded = wire::decode(message.to_string_view());
      if (!decoded.message) {
        if (throttle_.allow()) log::get()->warn("refused a message from the master: {}", decoded.error);
        continue;
      }
      if (const auto* request = std::get_if<wire::Request>(&*decoded.message)) {
        accept(c, *request);
      } else if (const auto* reject = std::get_if<wire::Reject>(&*decoded.message)) {
        log::get()->info("master says: {}; saying hello again", reject->reason);
        say_hello(c);
      } else if (!std::holds_alternative<wire::Heartbeat>(*decoded.message)) {
        if (throttle_.allow()) log::get()->warn("ignored an unexpected {} from the master", wire::kind(*decoded.message));
      }
    }
  }

  // Validates a request before any work; what is bad is answered with error results.
  void accept(Connection& c, const wire::Request& request) {
    ValidatedRequest validated = requests_.validate(request, c.id);
    if (!validated.refused.empty()) {
      if (throttle_.allow()) {
        log::get()->warn("refused {} genome(s) of a request, e.g. genome {}: {}", validated.refused.size(),
                         validated.refused.front().genome_id, validated.refused.front().error);
      }
      send_results(c, validated.refused);
    }
    if (validated.tasks.empty()) return;
    if (config_.null_evaluation) {
      std::vector<wire::Result> results;
      results.reserve(validated.tasks.size());
      for (const PoolTask& task : validated.tasks) {
        const double mean = std::accumulate(task.genes.begin(), task.genes.end(), 0.0) /
                            static_cast<double>(task.genes.size());
        results.push_back(wire::Result{.genome_id = task.genome_id, .fitness = mean, .steps = 1, .stop = "fell",
                                       .worker_id = c.id});
      }
      evaluations_ += results.size();
      send_results(c, results);
      return;
    }
    pool_->submit(std::move(validated.tasks));
  }

  void forward_results() {
    for (;;) {
      zmq::message_t wake;
      if (!wake_.recv(wake, zmq::recv_flags::dontwait)) break;
    }
    if (!pool_) return;
    std::vector<wire::Result> results = pool_->take_results();
    evaluations_ += results.size();
    if (!results.empty() && !connections_.front().dealer) {
      // The master re-sends what it leased to a connection it stopped hearing from.
      log::get()->info("discarded {} result(s) finished while disconnected from the master", results.size());
      return;
    }
    // One connection when evaluating for real (WorkerConfig::validate).
    send_results(connections_.front(), results);
  }

  const WorkerConfig& config_;
  const std::atomic<bool>& stop_;
  zmq::context_t context_;
  zmq::socket_t wake_;
  std::string worker_id_;
  std::vector<Connection> connections_;
  std::optional<EvaluationPool> pool_;  // after the context: joined before it closes
  RequestValidator requests_;
  log::Throttle throttle_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace

void WorkerConfig::validate() const {
  if (connect.empty()) throw std::invalid_argument("--connect must name the master's endpoint");
  if (threads < 1 || threads > 1024) throw std::invalid_argument("--threads must be in [1, 1024], got " + std::to_string(threads));
  if (window_per_thread < 1 || window_per_thread > 64) {
    throw std::invalid_argument("--window must be in [1, 64], got " + std::to_string(window_per_thread));
  }
  if (threads * window_per_thread > 4096) {
    throw std::invalid_argument("--threads x --window must be at most 4096, got " +
                                std::to_string(threads * window_per_thread));
  }
  if (connections < 1 || connections > 4096) {
    throw std::invalid_argument("--connections must be in [1, 4096], got " + std::to_string(connections));
  }
  if (connections > 1 && !null_evaluation) {
    throw std::invalid_argument("--connections > 1 is for --null-evaluation benchmarks; run --threads N instead");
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
