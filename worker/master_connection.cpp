#include "worker/master_connection.h"

#include <stdexcept>

#include "common/net/curve.h"

namespace bipedevo {
namespace {

// Results per message: a batch stays far below the codec's size limit even with long errors.
constexpr std::size_t kResultsPerMessage = 12;

}  // namespace

MasterConnection::MasterConnection(zmq::context_t& context, const WorkerConfig& config, std::string process_id,
                                   std::string slot)
    : context_(context), config_(config), process_id_(std::move(process_id)), slot_(std::move(slot)) {}

void MasterConnection::open() {
  ++count_;
  id_ = process_id_ + slot_ + ":" + std::to_string(count_);
  dealer_.emplace(context_, zmq::socket_type::dealer);
  dealer_->set(zmq::sockopt::linger, 0);
  dealer_->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(1 << 20));
  if (!config_.curve_server_key.empty()) {
    make_curve_client(*dealer_, read_curve_key(config_.curve_server_key), read_curve_key(config_.curve_secret_key));
  }
  try {
    dealer_->connect(config_.connect);
  } catch (const zmq::error_t& error) {
    throw std::invalid_argument("cannot connect to \"" + config_.connect + "\": " + error.what() +
                                " (an endpoint is tcp://HOST:PORT or ipc://PATH)");
  }
  say_hello();
  last_heard_ = last_heartbeat_ = Clock::now();
  if (backoff_ms_ == 0) backoff_ms_ = config_.reconnect_min_ms;
  if (slot_.empty() || count_ > 1) log::get()->info("connecting to {} as {}", config_.connect, id_);
}

void MasterConnection::say_hello() {
  send(wire::Hello{.worker_id = id_,
                   .build = std::string("bipedevo ") + BIPEDEVO_VERSION,
                   .capacity = static_cast<std::uint32_t>(config_.threads * config_.window_per_thread),
                   .threads = static_cast<std::uint32_t>(config_.threads),
                   .null_evaluation = config_.null_evaluation});
}

void MasterConnection::send(const wire::Message& message) {
  if (!dealer_) return;
  // A full pipe means the master is not reading: heartbeats then are pointless, results are
  // re-sent by the master's re-dispatch, so a dropped send loses nothing.
  (void)dealer_->send(zmq::buffer(wire::encode(message)), zmq::send_flags::dontwait);
}

void MasterConnection::send_results(std::vector<wire::Result>& results) {
  for (std::size_t first = 0; first < results.size(); first += kResultsPerMessage) {
    const std::size_t last = std::min(results.size(), first + kResultsPerMessage);
    if (last - first == 1) {
      send(results[first]);
    } else {
      send(wire::ResultBatch{{std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>(first)),
                              std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>(last))}});
    }
  }
}

std::vector<wire::Request> MasterConnection::drain() {
  std::vector<wire::Request> requests;
  while (dealer_) {
    zmq::message_t message;
    if (!dealer_->recv(message, zmq::recv_flags::dontwait)) break;
    last_heard_ = Clock::now();
    ever_heard_ = true;
    backoff_ms_ = config_.reconnect_min_ms;
    wire::Decoded decoded = wire::decode(message.to_string_view());
    if (!decoded.value) {
      if (throttle_.allow()) log::get()->warn("refused a message from the master: {}", decoded.error);
      continue;
    }
    if (auto* request = std::get_if<wire::Request>(&*decoded.value)) {
      requests.push_back(std::move(*request));
    } else if (const auto* reject = std::get_if<wire::Reject>(&*decoded.value)) {
      log::get()->info("master says: {}; saying hello again", reject->reason);
      say_hello();
    } else if (!std::holds_alternative<wire::Heartbeat>(*decoded.value)) {
      if (throttle_.allow()) log::get()->warn("ignored an unexpected {} from the master", wire::kind(*decoded.value));
    }
  }
  return requests;
}

bool MasterConnection::keep_alive(Clock::time_point now, bool may_reconnect) {
  if (!dealer_) {
    if (may_reconnect && now >= reconnect_at_) open();
    return false;
  }
  if (now - last_heartbeat_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms)) {
    send(wire::Heartbeat{id_});
    last_heartbeat_ = now;
  }
  if (now - last_heard_ <= std::chrono::milliseconds(config_.heartbeat_timeout_ms)) return false;
  if (ever_heard_) {
    log::get()->warn("master silent for {} ms; reconnecting in {} ms", config_.heartbeat_timeout_ms, backoff_ms_);
  } else {
    log::get()->warn("no answer from a master at {} yet: is it running, and can this host reach that address and "
                     "port? retrying in {} ms",
                     config_.connect, backoff_ms_);
  }
  dealer_.reset();
  reconnect_at_ = now + std::chrono::milliseconds(backoff_ms_);
  backoff_ms_ = std::min(2 * backoff_ms_, config_.reconnect_max_ms);
  return true;
}

}  // namespace bipedevo
