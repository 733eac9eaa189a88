#include "master/zmq_dispatcher.h"

#include <algorithm>
#include <cstring>

#include <zmq_addon.hpp>

#include <nlohmann/json.hpp>

#include "common/curve.h"
#include "common/digest.h"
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

}  // namespace

ZmqDispatcher::ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, EvaluationSettings settings,
                             const std::atomic<bool>& stop_requested)
    : config_(std::move(config)),
      settings_(std::move(settings)),
      model_json_(nlohmann::json(settings_.model).dump()),
      settings_id_(digest_hex(model_json_)),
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

void ZmqDispatcher::wait_for_workers(std::size_t count) {
  log::get()->info("waiting for {} workers before the first generation", count);
  while (workers_.size() < count) {
    if (stop_requested_) throw Interrupted();
    poll_once(std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
    housekeeping();
  }
  log::get()->info("{} workers connected", workers_.size());
}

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
  provisional_.assign(tasks.size(), std::nullopt);
  result_by_.assign(tasks.size(), std::string());
  verify_queue_.clear();
  index_of_.clear();
  asked_.clear();
  queue_.clear();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    index_of_[tasks[i].genome_id] = i;
    queue_.push_back(i);
  }
  pending_ = tasks.size();
  for (auto& [identity, worker] : workers_) {
    worker.leases.clear();
    mark_hungry(identity, worker);
  }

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
        if (throttle_.allow()) {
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
    if (throttle_.allow()) log::get()->warn("refused a message from a worker socket: {}", decoded.error);
    return;
  }
  const wire::Message& message = *decoded.message;
  if (const auto* hello = std::get_if<wire::Hello>(&message)) {
    if (banned_names_.contains(hello->worker_id.substr(0, hello->worker_id.rfind(':')))) {
      ++incidents_.unexpected_messages;
      if (throttle_.allow()) log::get()->warn("refused hello from excluded worker {}", hello->worker_id);
      return;
    }
    if (hello->null_evaluation && !config_.allow_null_workers) {
      ++incidents_.unexpected_messages;
      if (throttle_.allow()) {
        log::get()->warn("refused hello from {}: a --null-evaluation benchmark worker (its results are not "
                         "fitnesses); start the master with --allow-null-workers to benchmark",
                         hello->worker_id);
      }
      return;
    }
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
    worker.settings_sent = false;
    mark_hungry(identity, worker);
    if (hello->null_evaluation) {
      log::get()->debug("null-evaluation worker {} joined; {} connected", worker.name, workers_.size());
      return;
    }
    log::get()->info("worker {} joined (capacity {}, {} threads, build {}); {} connected", worker.name,
                     worker.capacity, hello->threads, hello->build, workers_.size());
    return;
  }
  auto it = workers_.find(identity);
  if (it == workers_.end()) {
    ++incidents_.unknown_workers;
    if (throttle_.allow()) {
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
  if (const auto* batch = std::get_if<wire::ResultBatch>(&message)) {
    for (const wire::Result& r : batch->results) {
      // A result may get the worker dropped (refused, or proven wrong): the rest are then late.
      auto w = workers_.find(identity);
      if (w == workers_.end()) {
        ++incidents_.late_results;
        continue;
      }
      on_result(identity, w->second, r);
    }
    return;
  }
  ++incidents_.unexpected_messages;
  if (throttle_.allow()) {
    log::get()->warn("refused an unexpected {} from worker {}", wire::kind(message), worker.name);
  }
}

void ZmqDispatcher::on_result(const std::string& identity, Worker& worker, const wire::Result& result) {
  if (worker.leases.erase(result.genome_id) > 0) mark_hungry(identity, worker);
  const auto index = index_of_.find(result.genome_id);
  const auto asked = asked_.find(result.genome_id);
  if (index == index_of_.end() || results_[index->second] || asked == asked_.end() ||
      std::find(asked->second.begin(), asked->second.end(), identity) == asked->second.end()) {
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
      worker.settings_sent = false;  // e.g. "unknown settings": the next request carries them
      if (throttle_.allow()) log::get()->error("worker {}, genome {}: {}", worker.name, result.genome_id, why);
    } else {
      ++incidents_.malformed_messages;
      if (throttle_.allow()) log::get()->warn("refused a result from {}: {}", worker.name, why);
    }
    // A worker that keeps failing is dropped rather than fed the same genomes forever.
    if (++worker.refused_results >= kMaxRefusedResults) drop_worker(identity, "too many refused results");
    return;
  }
  const std::size_t i = index->second;
  if (provisional_[i]) {
    // A second opinion, from another worker.
    if (provisional_[i]->by == identity) return;
    const Provisional first = *provisional_[i];
    provisional_[i].reset();
    const bool same = first.value.steps == value->steps && first.value.stop == value->stop &&
                      std::memcmp(&first.value.fitness, &value->fitness, sizeof(double)) == 0;
    if (same) {
      ++incidents_.verified;
      accept(i, *value, identity);
    } else {
      referee(i, first.value, first.by, *value, identity);
    }
    return;
  }
  if (sampled_for_verification(result.genome_id)) {
    provisional_[i] = Provisional{*value, identity};
    verify_queue_.push_back(i);
    return;
  }
  accept(i, *value, identity);
}

bool ZmqDispatcher::sampled_for_verification(std::uint64_t genome_id) const {
  if (config_.verify_fraction <= 0) return false;
  if (config_.verify_fraction >= 1) return true;
  // splitmix64 of the id and salt: a fixed pseudo-random share of the genomes.
  std::uint64_t state = genome_id + config_.verify_salt * 0x9e3779b97f4a7c15ull;
  return unit_interval(splitmix64(state)) < config_.verify_fraction;
}

void ZmqDispatcher::accept(std::size_t index, const EvaluationResult& value, const std::string& identity) {
  results_[index] = value;
  result_by_[index] = identity;
  --pending_;
  ++done_;
}

void ZmqDispatcher::referee(std::size_t index, const EvaluationResult& first, const std::string& first_by,
                            const EvaluationResult& second, const std::string& second_by) {
  ++incidents_.disagreements;
  // Evaluations are deterministic: the master's own evaluation says who is right.
  const EvaluationTask& task = tasks_[index];
  const EvaluationResult truth = evaluate_genome(task.genes, settings_.controller, settings_.model, settings_.steps);
  auto agrees = [&](const EvaluationResult& r) {
    return r.steps == truth.steps && r.stop == truth.stop && std::memcmp(&r.fitness, &truth.fitness, sizeof(double)) == 0;
  };
  for (const auto& [result, by] : {std::pair{first, first_by}, std::pair{second, second_by}}) {
    if (agrees(result)) continue;
    auto worker = workers_.find(by);
    const std::string name = worker != workers_.end() ? worker->second.name : by;
    log::get()->error("worker {} returned fitness {} for genome {} where the master computes {}: excluded", name,
                      result.fitness, task.genome_id, truth.fitness);
    ++incidents_.liars_excluded;
    if (worker != workers_.end()) banned_names_.insert(worker->second.name.substr(0, worker->second.name.rfind(':')));
    // Undo everything it contributed to this batch.
    for (std::size_t k = 0; k < results_.size(); ++k) {
      if (results_[k] && result_by_[k] == by) {
        results_[k].reset();
        ++pending_;
        --done_;
        queue_.push_back(k);
      }
      if (provisional_[k] && provisional_[k]->by == by) {
        provisional_[k].reset();
        queue_.push_back(k);
      }
    }
    drop_worker(by, "excluded: wrong results");
  }
  accept(index, truth, agrees(first) ? first_by : second_by);
}

std::string ZmqDispatcher::build_request(std::span<const std::size_t> indices, bool with_settings) const {
  wire::Request request{.run_id = config_.run_id,
                        .generation = tasks_[indices.front()].generation,
                        .controller = to_string(settings_.controller),
                        .steps = static_cast<std::uint32_t>(settings_.steps),
                        .model_json = with_settings ? model_json_ : std::string(),
                        .settings_id = settings_id_};
  request.genomes.reserve(indices.size());
  for (std::size_t index : indices) {
    const EvaluationTask& task = tasks_[index];
    request.genomes.push_back(wire::Genome{task.genome_id, {task.genes.begin(), task.genes.end()}});
  }
  return wire::encode(request);
}

void ZmqDispatcher::mark_hungry(const std::string& identity, Worker& worker) {
  if (worker.hungry || worker.leases.size() >= worker.capacity) return;
  worker.hungry = true;
  hungry_.push_back(identity);
}

std::size_t ZmqDispatcher::next_for(const std::string& identity) {
  // Second opinions first, from any worker but the one that gave the first.
  for (auto v = verify_queue_.begin(); v != verify_queue_.end(); ++v) {
    if (provisional_[*v] && provisional_[*v]->by != identity) {
      const std::size_t index = *v;
      verify_queue_.erase(v);
      return index;
    }
  }
  while (!queue_.empty()) {
    const std::size_t index = queue_.front();
    queue_.pop_front();
    if (!results_[index] && !provisional_[index]) return index;  // else done meanwhile (a late result)
  }
  return tasks_.size();
}

void ZmqDispatcher::dispatch() {
  // Workers with free credit, round-robin, one batch each per turn, while work remains. A batch
  // is at most the worker's free credit and its share of the queue, so that the last genomes of
  // a generation spread over the workers instead of queueing behind one.
  std::vector<std::string> parked;  // hungry, but nothing here it may take
  while ((!queue_.empty() || !verify_queue_.empty()) && !hungry_.empty()) {
    const std::string identity = hungry_.front();
    hungry_.pop_front();
    auto it = workers_.find(identity);
    if (it == workers_.end()) continue;  // dropped meanwhile
    Worker& worker = it->second;
    worker.hungry = false;
    const std::size_t free = worker.capacity - worker.leases.size();
    const std::size_t waiting = queue_.size() + verify_queue_.size();
    const std::size_t share = (waiting + 2 * workers_.size() - 1) / (2 * workers_.size());
    const std::size_t size = std::min({free, wire::kMaxBatch, std::max<std::size_t>(share, 1)});
    std::vector<std::size_t> batch;
    while (batch.size() < size) {
      const std::size_t index = next_for(identity);
      if (index == tasks_.size()) break;
      batch.push_back(index);
    }
    if (batch.empty()) {
      parked.push_back(identity);
      continue;
    }
    const std::string payload = build_request(batch, !worker.settings_sent);
    try {
      zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(payload)};
      zmq::send_multipart(router_, frames);
    } catch (const zmq::error_t&) {
      for (auto index = batch.rbegin(); index != batch.rend(); ++index) {
        if (provisional_[*index]) {
          verify_queue_.push_front(*index);
        } else {
          queue_.push_front(*index);
        }
      }
      drop_worker(identity, "unreachable");
      continue;
    }
    worker.settings_sent = true;
    for (std::size_t index : batch) {
      const std::uint64_t id = tasks_[index].genome_id;
      worker.leases.insert(id);
      asked_[id].push_back(identity);
    }
    mark_hungry(identity, worker);
  }
  for (const std::string& identity : parked) {
    if (auto it = workers_.find(identity); it != workers_.end()) mark_hungry(identity, it->second);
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
      if (provisional_[index->second]) {
        verify_queue_.push_front(index->second);
      } else {
        queue_.push_front(index->second);
      }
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
                   "worker errors: {}, workers lost: {}, re-dispatched: {}, verified: {}, disagreements: {}, "
                   "liars excluded: {}",
                   i.malformed_messages, i.unexpected_messages, i.unknown_workers, i.late_results, i.worker_errors,
                   i.workers_lost, i.redispatched, i.verified, i.disagreements, i.liars_excluded);
}

void ZmqDispatcher::housekeeping() {
  const auto now = Clock::now();
  // Drop the silent, then heartbeat the rest.
  const auto timeout = std::chrono::milliseconds(config_.heartbeat_timeout_ms);
  if (now - last_silence_check_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms / 4)) {
    last_silence_check_ = now;
    std::vector<std::string> silent;
    for (const auto& [identity, worker] : workers_) {
      if (now - worker.last_seen > timeout) silent.push_back(identity);
    }
    for (const std::string& identity : silent) drop_worker(identity, "heartbeat timeout");
  }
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
