#include "master/zmq_dispatcher.h"

#include <algorithm>
#include <tuple>

#include <zmq_addon.hpp>

#include <nlohmann/json.hpp>

#include "common/net/curve.h"
#include "common/util/digest.h"
#include "common/util/logging.h"
#include "master/result_validation.h"
#include "common/net/zmq_poll.h"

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

ZmqDispatcher::ZmqDispatcher(zmq::context_t& context, DispatcherConfig config, const std::atomic<bool>& stop_requested)
    : config_(std::move(config)),
      stop_requested_(stop_requested),
      router_(context, zmq::socket_type::router),
      verifier_(config_.verify_fraction, config_.verify_salt) {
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

void ZmqDispatcher::wait_for_workers(std::size_t count) {
  log::get()->info("waiting for {} workers before the first generation", count);
  while (workers_.size() < count) {
    if (stop_requested_) throw Interrupted();
    poll_once(std::chrono::milliseconds(config_.heartbeat_interval_ms / 2));
    housekeeping();
  }
  publish(true);
  log::get()->info("{} workers connected", workers_.size());
}

EvaluatorCounters ZmqDispatcher::counters() const {
  const std::lock_guard lock(published_mutex_);
  return published_;
}

std::vector<WorkerRow> ZmqDispatcher::workers() const {
  const std::lock_guard lock(published_mutex_);
  return published_workers_;
}

void ZmqDispatcher::publish(bool now) {
  const Clock::time_point at = Clock::now();
  if (!now && at - last_publish_ < std::chrono::milliseconds(50)) return;
  last_publish_ = at;
  std::vector<WorkerRow> rows;
  rows.reserve(workers_.size());
  for (const auto& [identity, w] : workers_.all()) {
    const double age = std::chrono::duration<double>(at - w.joined).count();
    rows.push_back({.worker_id = w.name, .threads = w.threads, .capacity = w.capacity, .evaluations_done = w.results,
                    .evaluations_per_second = age > 0 ? static_cast<double>(w.results) / age : 0,
                    .in_flight = static_cast<std::uint32_t>(w.leases.size()),
                    .seconds_since_heard = std::chrono::duration<double>(at - w.last_seen).count()});
  }
  const std::lock_guard lock(published_mutex_);
  std::uint64_t done = done_in_closed_;
  for (const auto& [id, job] : jobs_) done += job->leases.done_total();
  published_ = EvaluatorCounters{.evaluations_done = done,
                                 .workers_connected = static_cast<std::uint32_t>(workers_.size()),
                                 .in_flight = workers_.in_flight(),
                                 .queued = queued(),
                                 .waiting_for_workers = workers_.empty() && pending() > 0,
                                 .incidents = incidents_,
                                 .times = times_};
  published_workers_ = std::move(rows);
}

std::vector<EvaluationResult> ZmqDispatcher::evaluate(std::span<const EvaluationTask> tasks,
                                                      const EvaluationSettings& settings) {
  const JobId job = submit(tasks, settings);
  wait_finished(std::span(&job, 1));
  return take(job);
}

std::vector<ZmqDispatcher::JobId> ZmqDispatcher::wait_finished(std::span<const JobId> jobs) {
  for (;;) {
    std::vector<JobId> done;
    for (const JobId job : jobs) {
      if (finished(job)) done.push_back(job);
    }
    if (!done.empty()) return done;
    if (stop_requested_) throw Interrupted();
    step();
  }
}

ZmqDispatcher::JobId ZmqDispatcher::submit(std::span<const EvaluationTask> tasks, const EvaluationSettings& settings,
                                           const std::string& owner) {
  for (const EvaluationTask& task : tasks) {
    if (job_of_.contains(task.genome_id)) {
      throw std::invalid_argument("genome id " + std::to_string(task.genome_id) + " is in an open job already");
    }
  }
  auto job = std::make_unique<Job>();
  job->owner = owner;
  job->settings = settings;
  job->model_json = settings_json(settings.model, settings.body.get());
  job->settings_id = digest_hex(job->model_json);
  std::size_t genes = 0;
  for (const EvaluationTask& task : tasks) genes += task.genes.size();
  job->genes.reserve(genes);
  for (const EvaluationTask& task : tasks) job->genes.insert(job->genes.end(), task.genes.begin(), task.genes.end());
  job->tasks.reserve(tasks.size());
  std::size_t at = 0;
  for (const EvaluationTask& task : tasks) {
    job->tasks.push_back({task.genome_id, task.generation, std::span(job->genes).subspan(at, task.genes.size())});
    at += task.genes.size();
  }
  job->leases.open(job->tasks);
  const JobId id = next_job_++;
  for (const EvaluationTask& task : tasks) job_of_[task.genome_id] = id;
  turns_.add(job->owner, id);
  jobs_.emplace(id, std::move(job));
  publish(true);
  return id;
}

bool ZmqDispatcher::finished(JobId job) const {
  const auto it = jobs_.find(job);
  return it != jobs_.end() && it->second->leases.pending() == 0;
}

std::vector<EvaluationResult> ZmqDispatcher::take(JobId job) {
  std::vector<EvaluationResult> results = jobs_.at(job)->leases.results();
  forget(job);
  publish(true);
  return results;
}

void ZmqDispatcher::cancel(JobId job) {
  if (!jobs_.contains(job)) return;
  forget(job);
  publish(true);
}

void ZmqDispatcher::forget(JobId job) {
  const auto it = jobs_.find(job);
  done_in_closed_ += it->second->leases.done_total();
  for (const EvaluationTask& task : it->second->tasks) job_of_.erase(task.genome_id);
  turns_.remove(it->second->owner, job);
  jobs_.erase(it);
}

std::optional<ZmqDispatcher::Lease> ZmqDispatcher::find_lease(std::uint64_t genome_id) {
  const auto it = job_of_.find(genome_id);
  if (it == job_of_.end()) return std::nullopt;
  Job& job = *jobs_.at(it->second);
  return Lease{&job, *job.leases.find(genome_id)};
}

std::size_t ZmqDispatcher::queued() const {
  std::size_t n = 0;
  for (const auto& [id, job] : jobs_) n += job->leases.queued();
  return n;
}

std::size_t ZmqDispatcher::pending() const {
  std::size_t n = 0;
  for (const auto& [id, job] : jobs_) n += job->leases.pending();
  return n;
}

void ZmqDispatcher::step(std::span<zmq::pollitem_t> also) {
  dispatch();
  poll_once(std::chrono::milliseconds(config_.heartbeat_interval_ms / 2), also);
  housekeeping();
  publish();
}

void ZmqDispatcher::poll_once(std::chrono::milliseconds timeout, std::span<zmq::pollitem_t> also) {
  std::vector<zmq::pollitem_t> items{{router_.handle(), 0, ZMQ_POLLIN, 0}};
  items.insert(items.end(), also.begin(), also.end());
  poll_interruptible(items, timeout);
  for (std::size_t k = 0; k < also.size(); ++k) also[k].revents = items[k + 1].revents;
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
}

void ZmqDispatcher::handle(const std::string& identity, const std::string& payload) {
  const wire::Decoded decoded = wire::decode(payload);
  if (!decoded.value) {
    ++incidents_.malformed_messages;
    if (throttle_.allow()) log::get()->warn("refused a message from a worker socket: {}", decoded.error);
    return;
  }
  const wire::Message& message = *decoded.value;
  if (const auto* hello = std::get_if<wire::Hello>(&message)) return on_hello(identity, *hello);
  WorkerTable::Worker* worker = workers_.find(identity);
  if (worker == nullptr) {
    ++incidents_.unknown_workers;
    if (throttle_.allow()) {
      log::get()->warn("{} from a peer that has not said hello: asking it to", wire::kind(message));
    }
    send(identity, wire::Reject{"unknown worker: send hello"});
    return;
  }
  worker->last_seen = Clock::now();
  if (std::holds_alternative<wire::Heartbeat>(message)) return;
  if (const auto* result = std::get_if<wire::Result>(&message)) return on_result(identity, *result);
  if (const auto* batch = std::get_if<wire::ResultBatch>(&message)) {
    for (const wire::Result& r : batch->results) on_result(identity, r);
    return;
  }
  ++incidents_.unexpected_messages;
  if (throttle_.allow()) {
    log::get()->warn("refused an unexpected {} from worker {}", wire::kind(message), worker->name);
  }
}

void ZmqDispatcher::on_hello(const std::string& identity, const wire::Hello& hello) {
  if (workers_.excluded(hello.worker_id)) {
    ++incidents_.unexpected_messages;
    if (throttle_.allow()) log::get()->warn("refused hello from excluded worker {}", hello.worker_id);
    return;
  }
  if (hello.null_evaluation && !config_.allow_null_workers) {
    ++incidents_.unexpected_messages;
    if (throttle_.allow()) {
      log::get()->warn("refused hello from {}: a --null-evaluation benchmark worker (its results are not "
                       "fitnesses); start the master with --allow-null-workers to benchmark",
                       hello.worker_id);
    }
    return;
  }
  // A repeated hello means the worker restarted its work: what it held is re-queued.
  incidents_.redispatched += requeue(workers_.join(identity, hello.worker_id, hello.capacity, Clock::now()));
  workers_.find(identity)->threads = hello.threads;
  if (hello.null_evaluation) {
    log::get()->debug("null-evaluation worker {} joined; {} connected", hello.worker_id, workers_.size());
    return;
  }
  log::get()->info("worker {} joined (capacity {}, {} threads, build {}); {} connected", hello.worker_id,
                   hello.capacity, hello.threads, hello.build, workers_.size());
}

void ZmqDispatcher::on_result(const std::string& identity, const wire::Result& result) {
  // A result may have got the worker dropped (refused, or proven wrong): the rest are then late.
  WorkerTable::Worker* worker = workers_.find(identity);
  if (worker == nullptr) {
    ++incidents_.late_results;
    return;
  }
  if (worker->leases.erase(result.genome_id) > 0) workers_.mark_hungry(identity);
  const std::optional<Lease> lease = find_lease(result.genome_id);
  if (!lease || lease->job->leases.finished(lease->index) || !lease->job->leases.was_asked(lease->index, identity)) {
    ++incidents_.late_results;
    log::get()->debug("ignored a late or unrequested result for genome {} from {}", result.genome_id, worker->name);
    return;
  }
  LeaseBook& leases = lease->job->leases;
  const Checked<EvaluationResult> value =
      validate_result(result, lease->job->settings.steps, lease->job->settings.descriptors);
  if (!value) return on_refused_result(identity, *worker, *lease, result, value.error);
  ++worker->results;
  times_.add(result.eval_seconds);
  if (const auto& first = leases.provisional(lease->index)) {
    if (first->by != identity) on_second_opinion(*lease, *value, identity);
    return;
  }
  if (verifier_.sampled(result.genome_id)) {
    leases.hold(lease->index, *value, identity);
    return;
  }
  leases.accept(lease->index, *value, identity);
}

void ZmqDispatcher::on_refused_result(const std::string& identity, WorkerTable::Worker& worker, const Lease& lease,
                                      const wire::Result& result, const std::string& why) {
  lease.job->leases.retry(lease.index);
  if (!result.error.empty()) {
    ++incidents_.worker_errors;
    worker.settings_sent.clear();  // e.g. "unknown settings": the next request carries them
    if (throttle_.allow()) log::get()->error("worker {}, genome {}: {}", worker.name, result.genome_id, why);
  } else {
    ++incidents_.malformed_messages;
    if (throttle_.allow()) log::get()->warn("refused a result from {}: {}", worker.name, why);
  }
  // A worker that keeps failing is dropped rather than fed the same genomes forever.
  if (++worker.refused_results >= kMaxRefusedResults) drop_worker(identity, "too many refused results");
}

void ZmqDispatcher::on_second_opinion(const Lease& lease, const EvaluationResult& value, const std::string& identity) {
  LeaseBook& leases = lease.job->leases;
  const LeaseBook::Opinion first = leases.take_provisional(lease.index);
  if (identical(first.value, value)) {
    ++incidents_.verified;
    leases.accept(lease.index, value, identity);
    return;
  }
  ++incidents_.disagreements;
  const EvaluationTask& task = leases.task(lease.index);
  const Verifier::Verdict verdict = verifier_.referee(task.genes, lease.job->settings, first.value, value);
  if (verdict.first_wrong) exclude(first.by, task.genome_id, first.value.fitness, verdict.truth.fitness);
  if (verdict.second_wrong) exclude(identity, task.genome_id, value.fitness, verdict.truth.fitness);
  leases.accept(lease.index, verdict.truth, verdict.first_wrong ? identity : first.by);
}

void ZmqDispatcher::exclude(const std::string& identity, std::uint64_t genome_id, double claimed, double truth) {
  const WorkerTable::Worker* worker = workers_.find(identity);
  const std::string name = worker != nullptr ? worker->name : identity;
  log::get()->error("worker {} returned fitness {} for genome {} where the master computes {}: excluded", name,
                    claimed, genome_id, truth);
  ++incidents_.liars_excluded;
  if (worker != nullptr) workers_.exclude(worker->name);
  // Undo everything it contributed to the open jobs.
  for (auto& [id, job] : jobs_) job->leases.revoke(identity);
  drop_worker(identity, "excluded: wrong results");
}

std::string ZmqDispatcher::build_request(const Job& job, std::span<const std::size_t> indices,
                                         bool with_settings) const {
  wire::Request request{.run_id = config_.run_id,
                        .generation = job.leases.task(indices.front()).generation,
                        .controller = to_string(job.settings.controller),
                        .steps = static_cast<std::uint32_t>(job.settings.steps),
                        .model_json = with_settings ? job.model_json : std::string(),
                        .settings_id = job.settings_id,
                        .descriptors = job.settings.descriptors};
  request.genomes.reserve(indices.size());
  for (std::size_t index : indices) {
    const EvaluationTask& task = job.leases.task(index);
    request.genomes.push_back(wire::Genome{task.genome_id, {task.genes.begin(), task.genes.end()}});
  }
  return wire::encode(request);
}

void ZmqDispatcher::dispatch() {
  // Workers with free credit, round-robin, one batch each per turn, while work remains.
  std::vector<std::string> parked;  // hungry, but nothing here it may take
  while (queued() > 0) {
    const std::optional<std::string> identity = workers_.pop_hungry();
    if (!identity) break;
    if (!send_batch(*identity)) parked.push_back(*identity);
  }
  for (const std::string& identity : parked) workers_.mark_hungry(identity);
}

bool ZmqDispatcher::send_batch(const std::string& identity) {
  WorkerTable::Worker& worker = *workers_.find(identity);
  // At most the worker's free credit and its share of the queue, so that the last genomes of a
  // generation spread over the workers instead of queueing behind one.
  const std::size_t share = (queued() + 2 * workers_.size() - 1) / (2 * workers_.size());
  const std::size_t size = std::min({worker.free_credit(), wire::kMaxBatch, std::max<std::size_t>(share, 1)});
  // The owners in turn, starting after the one served last; an owner's jobs in order.
  std::vector<std::size_t> batch;
  Job* job = nullptr;
  turns_.offer([&](std::uint64_t id) {
    Job* candidate = jobs_.at(id).get();
    while (batch.size() < size) {
      const std::optional<std::size_t> index = candidate->leases.next_for(identity);
      if (!index) break;
      batch.push_back(*index);
    }
    if (batch.empty()) return false;
    job = candidate;
    return true;
  });
  if (job == nullptr) return false;
  turns_.served(job->owner);
  const std::string payload = build_request(*job, batch, !worker.has_settings(job->settings_id));
  try {
    zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(payload)};
    zmq::send_multipart(router_, frames);
  } catch (const zmq::error_t&) {
    for (auto index = batch.rbegin(); index != batch.rend(); ++index) job->leases.requeue(*index);
    drop_worker(identity, "unreachable");
    return true;
  }
  worker.sent_settings(job->settings_id);
  for (std::size_t index : batch) {
    worker.leases.insert(job->leases.task(index).genome_id);
    job->leases.leased(index, identity);
  }
  workers_.mark_hungry(identity);
  return true;
}

bool ZmqDispatcher::send(const std::string& identity, const wire::Message& message) {
  try {
    zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(wire::encode(message))};
    return zmq::send_multipart(router_, frames, zmq::send_flags::dontwait).has_value();
  } catch (const zmq::error_t&) {
    return false;
  }
}

std::size_t ZmqDispatcher::requeue(const std::set<std::uint64_t>& leases) {
  std::size_t requeued = 0;
  for (std::uint64_t id : leases) {
    if (const auto lease = find_lease(id); lease && lease->job->leases.requeue(lease->index)) ++requeued;
  }
  return requeued;
}

void ZmqDispatcher::drop_worker(const std::string& identity, const char* why) {
  const std::optional<WorkerTable::Worker> worker = workers_.remove(identity);
  if (!worker) return;
  const std::size_t requeued = requeue(worker->leases);
  incidents_.redispatched += requeued;
  ++incidents_.workers_lost;
  log::get()->warn("worker {} lost ({}): {} evaluations re-queued; {} workers left", worker->name, why, requeued,
                   workers_.size());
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
  if (now - last_silence_check_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms / 4)) {
    last_silence_check_ = now;
    const auto deadline = now - std::chrono::milliseconds(config_.heartbeat_timeout_ms);
    for (const std::string& identity : workers_.silent_since(deadline)) drop_worker(identity, "heartbeat timeout");
  }
  if (now - last_heartbeat_ >= std::chrono::milliseconds(config_.heartbeat_interval_ms)) {
    last_heartbeat_ = now;
    for (const std::string& identity : workers_.identities()) {
      if (!send(identity, wire::Heartbeat{"master"})) drop_worker(identity, "unreachable");
    }
  }
  if (workers_.empty() && pending() > 0 && now - last_waiting_log_ > std::chrono::seconds(10)) {
    last_waiting_log_ = now;
    log::get()->info("waiting for workers: {} evaluations pending", pending());
  }
}

}  // namespace bipedevo
