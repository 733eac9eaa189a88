#include "master/zmq_dispatcher.h"

#include <zmq_addon.hpp>

#include <nlohmann/json.hpp>

#include "common/curve.h"
#include "common/logging.h"
#include "master/result_validation.h"
#include "common/zmq_poll.h"

namespace bipedevo {
namespace {

// Frames a ROUTER may hold per peer before it drops (bounded memory under a flood).
constexpr int kHighWaterMark = 10000;
// Larger messages close the sender's connection inside ZeroMQ (memory bound); smaller
// oversized ones reach the codec and are refused with a log line.
constexpr std::int64_t kTransportMaxMessageBytes = 1 << 20;
// Refused results (errors, malformed) after which a worker is dropped.
constexpr int kMaxRefusedResults = 3;

log::Throttle& refusal_throttle() {
  thread_local log::Throttle throttle;
  return throttle;
}

}  // namespace

ZmqDispatcher::ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, EvaluationSettings settings,
                             const std::atomic<bool>& stop_requested)
    : config_(std::move(config)),
      settings_(std::move(settings)),
      model_json_(nlohmann::json(settings_.model).dump()),
      stop_requested_(stop_requested),
      router_(context, zmq::socket_type::router) {
  router_.set(zmq::sockopt::router_mandatory, 1);
  router_.set(zmq::sockopt::linger, 0);
  router_.set(zmq::sockopt::sndhwm, kHighWaterMark);
  router_.set(zmq::sockopt::rcvhwm, kHighWaterMark);
  router_.set(zmq::sockopt::maxmsgsize, kTransportMaxMessageBytes);
  if (!config_.curve_secret_key.empty()) make_curve_server(router_, config_.curve_secret_key);
  try {
    router_.bind(config_.bind);
  } catch (const zmq::error_t& error) {
    throw std::runtime_error("cannot bind worker endpoint " + config_.bind + ": " + error.what());
  }
  log::get()->info("waiting for workers on {}", endpoint());
}

std::string ZmqDispatcher::endpoint() const { return router_.get(zmq::sockopt::last_endpoint); }

void ZmqDispatcher::add_participant(PollParticipant& participant) { participants_.push_back(&participant); }

EvaluatorCounters ZmqDispatcher::counters() const {
  std::uint64_t in_flight = 0;
  for (const auto& [identity, worker] : workers_) in_flight += worker.leases.size();
  return EvaluatorCounters{.evaluations_done = done_,
                           .workers_connected = static_cast<std::uint32_t>(workers_.size()),
                           .in_flight = in_flight,
                           .queued = queue_.size(),
                           .waiting_for_workers = workers_.empty() && pending_ > 0};
}

std::vector<EvaluationResult> ZmqDispatcher::evaluate(std::span<const EvaluationTask> tasks) {
  tasks_ = tasks;
  results_.assign(tasks.size(), std::nullopt);
  index_of_.clear();
  asked_.clear();
  queue_.clear();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    index_of_[tasks[i].genome_id] = i;
    queue_.push_back(i);
  }
  pending_ = tasks.size();
  for (auto& [identity, worker] : workers_) worker.leases.clear();

  while (pending_ > 0) {
    if (stop_requested_) throw Interrupted();
    dispatch();
    poll_once(std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
    housekeeping();
  }
  std::vector<EvaluationResult> results;
  results.reserve(tasks.size());
  for (auto& result : results_) results.push_back(*result);
  tasks_ = {};
  return results;
}

void ZmqDispatcher::poll_once(std::chrono::milliseconds timeout) {
  std::vector<zmq::pollitem_t> items{{router_.handle(), 0, ZMQ_POLLIN, 0}};
  for (PollParticipant* p : participants_) items.push_back({p->socket().handle(), 0, ZMQ_POLLIN, 0});
  poll_interruptible(items, timeout);
  if (items[0].revents & ZMQ_POLLIN) {
    // Drain what is there, one message at a time.
    for (;;) {
      std::vector<zmq::message_t> frames;
      if (!zmq::recv_multipart(router_, std::back_inserter(frames), zmq::recv_flags::dontwait)) break;
      if (frames.size() != 2) {
        ++incidents_.malformed_messages;
        if (refusal_throttle().allow()) {
          log::get()->warn("refused a message of {} frames (expected identity + one payload)", frames.size());
        }
        continue;
      }
      handle(frames[0].to_string(), frames[1].to_string());
    }
  }
  for (std::size_t i = 0; i < participants_.size(); ++i) {
    if (items[i + 1].revents & ZMQ_POLLIN) participants_[i]->on_readable();
  }
}

void ZmqDispatcher::handle(const std::string& identity, const std::string& payload) {
  const wire::Decoded decoded = wire::decode(payload);
  if (!decoded.message) {
    ++incidents_.malformed_messages;
    if (refusal_throttle().allow()) log::get()->warn("refused a message from a worker socket: {}", decoded.error);
    return;
  }
  const wire::Message& message = *decoded.message;
  if (const auto* hello = std::get_if<wire::Hello>(&message)) {
    auto [it, fresh] = workers_.try_emplace(identity);
    Worker& worker = it->second;
    if (!fresh) {
      // A repeated hello means the worker restarted its work: what it held is re-queued.
      for (std::uint64_t id : worker.leases) {
        if (auto index = index_of_.find(id); index != index_of_.end() && !results_[index->second]) {
          queue_.push_front(index->second);
          ++incidents_.redispatched;
        }
      }
      worker.leases.clear();
    }
    worker.name = hello->worker_id;
    worker.capacity = hello->capacity;
    worker.last_seen = Clock::now();
    log::get()->info("worker {} joined (capacity {}, {} threads, build {}); {} connected", worker.name,
                     worker.capacity, hello->threads, hello->build, workers_.size());
    return;
  }
  auto it = workers_.find(identity);
  if (it == workers_.end()) {
    ++incidents_.unknown_workers;
    if (refusal_throttle().allow()) {
      log::get()->warn("{} from a peer that has not said hello: asking it to", wire::kind(message));
    }
    send(identity, wire::Reject{"unknown worker: send hello"});
    return;
  }
  Worker& worker = it->second;
  worker.last_seen = Clock::now();
  if (std::holds_alternative<wire::Heartbeat>(message)) return;
  if (const auto* result = std::get_if<wire::Result>(&message)) {
    on_result(identity, worker, *result);
    return;
  }
  ++incidents_.unexpected_messages;
  if (refusal_throttle().allow()) {
    log::get()->warn("refused an unexpected {} from worker {}", wire::kind(message), worker.name);
  }
}

void ZmqDispatcher::on_result(const std::string& identity, Worker& worker, const wire::Result& result) {
  worker.leases.erase(result.genome_id);
  const auto index = index_of_.find(result.genome_id);
  const auto asked = asked_.find(result.genome_id);
  if (index == index_of_.end() || results_[index->second] || asked == asked_.end() ||
      !asked->second.contains(identity)) {
    ++incidents_.late_results;
    log::get()->debug("ignored a late or unrequested result for genome {} from {}", result.genome_id, worker.name);
    return;
  }
  std::string why;
  const std::optional<EvaluationResult> value = validate_result(result, settings_.steps, why);
  if (!value) {
    queue_.push_back(index->second);
    if (!result.error.empty()) {
      ++incidents_.worker_errors;
      if (refusal_throttle().allow()) log::get()->error("worker {}, genome {}: {}", worker.name, result.genome_id, why);
    } else {
      ++incidents_.malformed_messages;
      if (refusal_throttle().allow()) log::get()->warn("refused a result from {}: {}", worker.name, why);
    }
    // A worker that keeps failing is dropped rather than fed the same genomes forever.
    if (++worker.refused_results >= kMaxRefusedResults) drop_worker(identity, "too many refused results");
    return;
  }
  results_[index->second] = *value;
  --pending_;
  ++done_;
}

std::string ZmqDispatcher::build_request(const EvaluationTask& task) const {
  return wire::encode(wire::Request{.run_id = config_.run_id,
                                    .generation = task.generation,
                                    .genome_id = task.genome_id,
                                    .controller = to_string(settings_.controller),
                                    .genes = {task.genes.begin(), task.genes.end()},
                                    .steps = static_cast<std::uint32_t>(settings_.steps),
                                    .model_json = model_json_});
}

void ZmqDispatcher::dispatch() {
  // Round-robin, one request per worker with free credit per pass, until the queue is empty.
  bool progress = true;
  while (!queue_.empty() && progress) {
    progress = false;
    for (auto it = workers_.begin(); it != workers_.end() && !queue_.empty();) {
      Worker& worker = it->second;
      const std::string identity = it->first;
      ++it;
      if (worker.leases.size() >= worker.capacity) continue;
      const std::size_t index = queue_.front();
      queue_.pop_front();
      if (results_[index]) continue;  // done meanwhile (a late result from an earlier lease)
      const EvaluationTask& task = tasks_[index];
      const std::string payload = build_request(task);
      try {
        zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(payload)};
        zmq::send_multipart(router_, frames);
      } catch (const zmq::error_t&) {
        queue_.push_front(index);
        drop_worker(identity, "unreachable");
        progress = true;
        break;  // the map changed under the iterator
      }
      worker.leases.insert(task.genome_id);
      asked_[task.genome_id].insert(identity);
      progress = true;
    }
  }
}

bool ZmqDispatcher::send(const std::string& identity, const wire::Message& message) {
  try {
    zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(wire::encode(message))};
    return zmq::send_multipart(router_, frames, zmq::send_flags::dontwait).has_value();
  } catch (const zmq::error_t&) {
    return false;
  }
}

void ZmqDispatcher::drop_worker(const std::string& identity, const char* why) {
  auto it = workers_.find(identity);
  if (it == workers_.end()) return;
  std::size_t requeued = 0;
  for (std::uint64_t id : it->second.leases) {
    if (auto index = index_of_.find(id); index != index_of_.end() && !results_[index->second]) {
      queue_.push_front(index->second);
      ++requeued;
    }
  }
  incidents_.redispatched += requeued;
  ++incidents_.workers_lost;
  log::get()->warn("worker {} lost ({}): {} evaluations re-queued; {} workers left", it->second.name, why, requeued,
                   workers_.size() - 1);
  workers_.erase(it);
}

void ZmqDispatcher::log_incidents() const {
  const DispatcherIncidents& i = incidents_;
  log::get()->info("incidents: malformed messages: {}, unexpected messages: {}, unknown workers: {}, late results: {}, "
                   "worker errors: {}, workers lost: {}, re-dispatched: {}",
                   i.malformed_messages, i.unexpected_messages, i.unknown_workers, i.late_results, i.worker_errors,
                   i.workers_lost, i.redispatched);
}

void ZmqDispatcher::housekeeping() {
  const auto now = Clock::now();
  // Drop the silent, then heartbeat the rest.
  const auto timeout = std::chrono::milliseconds(config_.heartbeat_timeout_ms);
  std::vector<std::string> silent;
  for (const auto& [identity, worker] : workers_) {
    if (now - worker.last_seen > timeout) silent.push_back(identity);
  }
  for (const std::string& identity : silent) drop_worker(identity, "heartbeat timeout");
  if (now - last_heartbeat_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms)) {
    last_heartbeat_ = now;
    std::vector<std::string> unreachable;
    for (const auto& [identity, worker] : workers_) {
      if (!send(identity, wire::Heartbeat{"master"})) unreachable.push_back(identity);
    }
    for (const std::string& identity : unreachable) drop_worker(identity, "unreachable");
  }
  if (workers_.empty() && pending_ > 0 && now - last_waiting_log_ > std::chrono::seconds(10)) {
    last_waiting_log_ = now;
    log::get()->info("waiting for workers: {} evaluations pending", pending_);
  }
}

}  // namespace bipedevo
