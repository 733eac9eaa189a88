#include "master/evaluation_service.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <zmq_addon.hpp>

#include "common/net/curve.h"
#include "common/util/digest.h"

namespace bipedevo {
namespace {

// Frames the client ROUTER may hold per peer (replies to a client that stopped reading).
constexpr int kHighWaterMark = 1000;

std::string hex(const std::string& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += kDigits[c >> 4];
    out += kDigits[c & 15];
  }
  return out;
}

}  // namespace

EvaluationService::EvaluationService(zmq::context_t& context, ServiceConfig config, ZmqDispatcher& dispatcher,
                                     const std::atomic<bool>& stop_requested)
    : config_(std::move(config)),
      dispatcher_(dispatcher),
      stop_requested_(stop_requested),
      router_(context, zmq::socket_type::router) {
  router_.set(zmq::sockopt::linger, 0);
  router_.set(zmq::sockopt::sndhwm, kHighWaterMark);
  router_.set(zmq::sockopt::rcvhwm, kHighWaterMark);
  // Larger messages close the sender's connection inside ZeroMQ (a client splits its batches).
  router_.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(wire::kMaxClientMessageBytes));
  if (!config_.curve_secret_key.empty()) make_curve_server(router_, config_.curve_secret_key);
  try {
    router_.bind(config_.bind);
  } catch (const zmq::error_t& error) {
    throw std::runtime_error("cannot bind client endpoint " + config_.bind + ": " + error.what());
  }
  log::get()->info("evaluation service: clients connect to {}", endpoint());
}

std::string EvaluationService::endpoint() const { return router_.get(zmq::sockopt::last_endpoint); }

void EvaluationService::run() {
  while (!stop_requested_) {
    zmq::pollitem_t clients{router_.handle(), 0, ZMQ_POLLIN, 0};
    dispatcher_.step(std::span(&clients, 1));
    if (clients.revents & ZMQ_POLLIN) receive();
    reply_finished();
    drop_silent();
  }
  log::get()->info("evaluation service stopping: {} batches served, {} refused, {} cancelled, {} cache hits, "
                   "{} replies dropped",
                   counters_.batches_served, counters_.batches_refused, counters_.batches_cancelled,
                   counters_.cache_hits, counters_.replies_dropped);
}

void EvaluationService::receive() {
  for (;;) {
    std::vector<zmq::message_t> frames;
    if (!zmq::recv_multipart(router_, std::back_inserter(frames), zmq::recv_flags::dontwait)) break;
    if (frames.size() != 2) {
      ++counters_.messages_refused;
      if (throttle_.allow()) log::get()->warn("client socket: refused a message of {} frames", frames.size());
      continue;
    }
    handle(frames[0].to_string(), frames[1].to_string());
  }
}

void EvaluationService::handle(const std::string& identity, const std::string& payload) {
  auto [it, added] = clients_.try_emplace(identity);
  Client& client = it->second;
  if (added) client.name = hex(identity);
  client.last_seen = Clock::now();
  wire::Decoded decoded = wire::decode(payload, wire::kMaxClientMessageBytes);
  if (!decoded.value) {
    ++counters_.messages_refused;
    if (throttle_.allow()) log::get()->warn("client {}: refused a message: {}", client.name, decoded.error);
    send(identity, wire::Reject{decoded.error});
    return;
  }
  wire::Message& message = *decoded.value;
  if (auto* batch = std::get_if<wire::ClientBatch>(&message)) return on_batch(identity, client, *batch);
  if (const auto* cancelled = std::get_if<wire::ClientCancel>(&message)) {
    for (std::uint64_t id : cancelled->batch_ids) cancel(client, id);
    return;
  }
  if (std::holds_alternative<wire::Heartbeat>(message)) {
    send(identity, wire::Heartbeat{"master"});
    return;
  }
  ++counters_.messages_refused;
  if (throttle_.allow()) log::get()->warn("client {}: refused an unexpected {}", client.name, wire::kind(message));
  send(identity, wire::Reject{"unexpected " + wire::kind(message) + " on the client socket"});
}

void EvaluationService::refuse(const std::string& identity, Client& client, std::uint64_t batch_id,
                               const std::string& why) {
  ++counters_.batches_refused;
  if (throttle_.allow()) log::get()->warn("client {}: refused batch {}: {}", client.name, batch_id, why);
  send(identity, wire::ClientReply{.batch_id = batch_id, .error = why});
}

namespace {

// Why a client's batch is refused ("" if it is not), its settings read into `settings`: the genome
// count, the settings, the genes' count and each genome's genes.
std::string refusal_of(const wire::ClientBatch& request, EvaluationSettings& settings) {
  if (request.genome_count < 1 || request.genome_count > wire::kMaxClientGenomes) {
    return "a batch holds 1 to " + std::to_string(wire::kMaxClientGenomes) + " genomes, got " +
           std::to_string(request.genome_count) + " (split larger ones)";
  }
  try {
    SentSettings sent = parse_settings_json(request.model_json);
    settings = evaluation_settings(request.controller, request.steps, std::move(sent.model));
    settings.descriptors = request.descriptors;
    settings.body = std::move(sent.body);
  } catch (const std::exception& error) {
    return std::string("settings refused: ") + error.what();
  }
  const std::size_t length = static_cast<std::size_t>(genome_layout(settings).genes());
  const std::size_t count = request.genome_count;
  if (request.genes.size() != count * length) {
    return std::to_string(request.genes.size()) + " genes for " + std::to_string(count) + " genomes: a " +
           request.controller + " genome has " + std::to_string(length) + " genes, so " +
           std::to_string(count * length) + " were expected";
  }
  const std::span<const double> genes(request.genes);
  for (std::size_t k = 0; k < count; ++k) {
    try {
      validate_genes(genes.subspan(k * length, length), settings.controller, genome_layout(settings).pairs,
                     genome_layout(settings).leg_joints);
    } catch (const std::exception& error) {
      return "genome " + std::to_string(k) + ": " + error.what();
    }
  }
  return "";
}

// The K-th genome's answer in REPLY (its descriptors too, when the reply has room for them).
void set_reply(wire::ClientReply& reply, std::size_t k, const EvaluationResult& r) {
  reply.fitness[k] = r.fitness;
  reply.steps[k] = static_cast<std::uint32_t>(r.steps);
  reply.stop[k] = to_string(r.stop);
  if (!reply.descriptors.empty() && r.descriptors) {
    std::copy(r.descriptors->begin(), r.descriptors->end(), reply.descriptors.begin() + static_cast<std::ptrdiff_t>(k * kGaitDescriptorCount));
  }
}

}  // namespace

void EvaluationService::on_batch(const std::string& identity, Client& client, wire::ClientBatch& request) {
  const std::uint64_t id = request.batch_id;
  if (client.batches.contains(id)) return refuse(identity, client, id, "batch " + std::to_string(id) + " is in flight already");
  if (client.batches.size() >= kMaxBatchesPerClient) {
    return refuse(identity, client, id,
                  "too many batches in flight (" + std::to_string(kMaxBatchesPerClient) + "): wait for replies");
  }
  EvaluationSettings settings;
  if (const std::string why = refusal_of(request, settings); !why.empty()) return refuse(identity, client, id, why);
  const std::size_t length = static_cast<std::size_t>(genome_layout(settings).genes());
  const std::size_t count = request.genome_count;
  const std::span<const double> genes(request.genes);

  // The cache and repeats within the batch: each distinct genome is evaluated once.
  // (A result without descriptors does not answer a batch that asks for them.)
  const std::string prefix = request.controller + ":" + std::to_string(settings.steps) + ":" +
                             digest_hex(nlohmann::json(settings.model).dump()) + (settings.descriptors ? ":d:" : ":");
  Batch batch;
  batch.reply = wire::ClientReply{.batch_id = id, .fitness = std::vector<double>(count),
                                  .steps = std::vector<std::uint32_t>(count), .stop = std::vector<std::string>(count),
                                  .descriptors = std::vector<double>(settings.descriptors ? count * kGaitDescriptorCount : 0)};
  batch.job_slot.assign(count, SIZE_MAX);
  std::vector<EvaluationTask> tasks;
  std::unordered_map<std::string, std::size_t> task_of;
  for (std::size_t k = 0; k < count; ++k) {
    const std::span<const double> g = genes.subspan(k * length, length);
    std::string key = prefix;
    key.append(reinterpret_cast<const char*>(g.data()), g.size_bytes());
    if (config_.cache) {
      if (const auto hit = cache_.find(key); hit != cache_.end()) {
        set_reply(batch.reply, k, hit->second);
        ++batch.reply.cache_hits;
        continue;
      }
    }
    const auto [slot, fresh] = task_of.try_emplace(key, tasks.size());
    if (fresh) {
      tasks.push_back(EvaluationTask{.genome_id = next_genome_id_++, .generation = 0, .genes = g});
      batch.keys.push_back(std::move(key));
    }
    batch.job_slot[k] = slot->second;
  }
  counters_.cache_hits += batch.reply.cache_hits;
  log::get()->debug("client {}: batch {} of {} genomes ({} to evaluate)", client.name, id, count, tasks.size());
  if (!tasks.empty()) batch.job = dispatcher_.submit(tasks, settings, identity);
  client.batches.emplace(id, std::move(batch));
}

void EvaluationService::reply_finished() {
  for (auto& [identity, client] : clients_) {
    for (auto it = client.batches.begin(); it != client.batches.end();) {
      Batch& batch = it->second;
      if (batch.job != 0 && !dispatcher_.finished(batch.job)) {
        ++it;
        continue;
      }
      if (batch.job != 0) {
        const std::vector<EvaluationResult> results = dispatcher_.take(batch.job);
        for (std::size_t t = 0; t < results.size(); ++t) remember(batch.keys[t], results[t]);
        for (std::size_t k = 0; k < batch.job_slot.size(); ++k) {
          if (batch.job_slot[k] == SIZE_MAX) continue;
          set_reply(batch.reply, k, results[batch.job_slot[k]]);
        }
      }
      send(identity, batch.reply);
      ++counters_.batches_served;
      it = client.batches.erase(it);
    }
  }
}

void EvaluationService::remember(const std::string& key, const EvaluationResult& result) {
  if (!config_.cache) return;
  if (!cache_.emplace(key, result).second) return;
  cache_order_.push_back(key);
  if (cache_order_.size() > kCacheEntries) {
    cache_.erase(cache_order_.front());
    cache_order_.pop_front();
  }
}

void EvaluationService::cancel(Client& client, std::uint64_t batch_id) {
  const auto it = client.batches.find(batch_id);
  if (it == client.batches.end()) return;
  if (it->second.job != 0) dispatcher_.cancel(it->second.job);
  client.batches.erase(it);
  ++counters_.batches_cancelled;
}

void EvaluationService::drop_silent() {
  const auto now = Clock::now();
  if (now - last_silence_check_ < std::chrono::milliseconds(config_.heartbeat_timeout_ms / 4)) return;
  last_silence_check_ = now;
  const auto deadline = now - std::chrono::milliseconds(config_.heartbeat_timeout_ms);
  for (auto it = clients_.begin(); it != clients_.end();) {
    Client& client = it->second;
    if (client.last_seen >= deadline) {
      ++it;
      continue;
    }
    if (!client.batches.empty()) {
      log::get()->warn("client {} silent for {} ms: its {} batch(es) cancelled", client.name,
                       config_.heartbeat_timeout_ms, client.batches.size());
    }
    while (!client.batches.empty()) cancel(client, client.batches.begin()->first);
    it = clients_.erase(it);
  }
}

void EvaluationService::send(const std::string& identity, const wire::Message& message) {
  try {
    zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(wire::encode(message))};
    // A client that stopped reading loses its replies, not the service's time.
    if (zmq::send_multipart(router_, frames, zmq::send_flags::dontwait)) return;
  } catch (const zmq::error_t&) {
  }
  ++counters_.replies_dropped;
  if (throttle_.allow()) {
    log::get()->warn("client {}: dropped a {} (its queue is full or it is gone)", hex(identity), wire::kind(message));
  }
}

}  // namespace bipedevo
