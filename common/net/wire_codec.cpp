#include "common/net/wire_codec.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <google/protobuf/stubs/logging.h>

#include "bipedevo/v2/bipedevo.pb.h"
#include "common/util/logging.h"

namespace bipedevo::wire {
namespace {

namespace pb = ::bipedevo::v2;

template <typename Repeated>
std::vector<double> to_vector(const Repeated& values) {
  return {values.begin(), values.end()};
}

struct Encoder {
  pb::Envelope& envelope;
  void operator()(const Hello& m) const {
    auto* h = envelope.mutable_hello();
    h->set_protocol_version(m.protocol_version);
    h->set_worker_id(m.worker_id);
    h->set_build(m.build);
    h->set_capacity(m.capacity);
    h->set_threads(m.threads);
    h->set_null_evaluation(m.null_evaluation);
  }
  void operator()(const Request& m) const {
    auto* r = envelope.mutable_request();
    r->set_run_id(m.run_id);
    r->set_generation(m.generation);
    r->set_controller(m.controller);
    r->set_steps(m.steps);
    r->set_model_json(m.model_json);
    r->set_settings_id(m.settings_id);
    r->set_descriptors(m.descriptors);
    for (const Genome& genome : m.genomes) {
      auto* g = r->add_genomes();
      g->set_genome_id(genome.genome_id);
      g->mutable_genes()->Add(genome.genes.begin(), genome.genes.end());
    }
  }
  void operator()(const Result& m) const { fill(m, envelope.mutable_result()); }
  void operator()(const ResultBatch& m) const {
    auto* batch = envelope.mutable_result_batch();
    for (const Result& result : m.results) fill(result, batch->add_results());
  }
  static void fill(const Result& m, pb::EvaluationResult* r) {
    r->set_genome_id(m.genome_id);
    r->set_fitness(m.fitness);
    r->set_steps(m.steps);
    r->set_stop(m.stop);
    r->set_worker_id(m.worker_id);
    r->set_eval_seconds(m.eval_seconds);
    r->set_error(m.error);
    r->mutable_descriptors()->Add(m.descriptors.begin(), m.descriptors.end());
  }
  void operator()(const Heartbeat& m) const { envelope.mutable_heartbeat()->set_worker_id(m.worker_id); }
  void operator()(const ProgressRequest& m) const {
    auto* r = envelope.mutable_progress_request();
    r->set_include_best_genome(m.include_best_genome);
    r->set_include_history(m.include_history);
    r->set_history_from(m.history_from);
    r->set_include_workers(m.include_workers);
    r->set_include_generation_best(m.include_generation_best);
    r->set_generation_best(m.generation_best);
  }
  void operator()(const ProgressReply& m) const {
    auto* p = envelope.mutable_progress_reply();
    p->set_run_id(m.run_id);
    p->set_controller(m.controller);
    p->set_generation(m.generation);
    p->set_generations(m.generations);
    p->set_best_fitness(m.best_fitness);
    p->set_mean_fitness(m.mean_fitness);
    p->set_median_fitness(m.median_fitness);
    p->set_evaluations_done(m.evaluations_done);
    p->set_evaluations_per_second(m.evaluations_per_second);
    p->set_workers_connected(m.workers_connected);
    p->set_elapsed_seconds(m.elapsed_seconds);
    p->set_remaining_seconds(m.remaining_seconds);
    p->set_state(m.state);
    p->mutable_best_genes()->Add(m.best_genes.begin(), m.best_genes.end());
    p->set_evaluations_in_flight(m.evaluations_in_flight);
    p->set_evaluations_queued(m.evaluations_queued);
    for (const GenerationSummary& g : m.history) {
      auto* row = p->add_history();
      row->set_generation(g.generation);
      row->set_best(g.best);
      row->set_mean(g.mean);
      row->set_median(g.median);
      row->set_worst(g.worst);
      row->set_evaluations(g.evaluations);
      row->set_cache_hits(g.cache_hits);
      row->mutable_stops()->Add(g.stops.begin(), g.stops.end());
      row->set_diversity(g.diversity);
      row->set_distinct(g.distinct);
      row->mutable_island_best()->Add(g.island_best.begin(), g.island_best.end());
      row->set_migration(g.migration);
    }
    for (const WorkerSummary& w : m.workers) {
      auto* row = p->add_workers();
      row->set_worker_id(w.worker_id);
      row->set_threads(w.threads);
      row->set_capacity(w.capacity);
      row->set_evaluations_done(w.evaluations_done);
      row->set_evaluations_per_second(w.evaluations_per_second);
      row->set_in_flight(w.in_flight);
      row->set_seconds_since_heard(w.seconds_since_heard);
    }
    for (const std::string& reason : m.stop_reasons) p->add_stop_reasons(reason);
    p->set_generation_best_json(m.generation_best_json);
  }
  void operator()(const Reject& m) const { envelope.mutable_reject()->set_reason(m.reason); }
  void operator()(const ClientBatch& m) const {
    auto* b = envelope.mutable_client_batch();
    b->set_batch_id(m.batch_id);
    b->set_controller(m.controller);
    b->set_steps(m.steps);
    b->set_model_json(m.model_json);
    b->set_genome_count(m.genome_count);
    b->mutable_genes()->Add(m.genes.begin(), m.genes.end());
    b->set_descriptors(m.descriptors);
  }
  void operator()(const ClientReply& m) const {
    auto* r = envelope.mutable_client_reply();
    r->set_batch_id(m.batch_id);
    r->set_error(m.error);
    r->mutable_fitness()->Add(m.fitness.begin(), m.fitness.end());
    r->mutable_steps()->Add(m.steps.begin(), m.steps.end());
    for (const std::string& stop : m.stop) r->add_stop(stop);
    r->set_cache_hits(m.cache_hits);
    r->mutable_descriptors()->Add(m.descriptors.begin(), m.descriptors.end());
  }
  void operator()(const ClientCancel& m) const {
    envelope.mutable_client_cancel()->mutable_batch_ids()->Add(m.batch_ids.begin(), m.batch_ids.end());
  }
};

Decoded refuse(std::string why) { return Decoded{std::nullopt, std::move(why)}; }

// A well-formed result, or why not.
Checked<Result> read_result(const pb::EvaluationResult& r) {
  if (r.error().empty() && !std::isfinite(r.fitness())) {
    return Checked<Result>::refused("result for genome " + std::to_string(r.genome_id()) + ": fitness is not finite");
  }
  if (r.stop().size() > 32 || r.worker_id().size() > 256 || r.error().size() > 4096) {
    return Checked<Result>::refused("result: a text field is too long");
  }
  if (static_cast<std::size_t>(r.descriptors_size()) > kMaxDescriptors) {
    return Checked<Result>::refused("result for genome " + std::to_string(r.genome_id()) + ": " +
                                    std::to_string(r.descriptors_size()) + " descriptors, at most " +
                                    std::to_string(kMaxDescriptors));
  }
  if (std::any_of(r.descriptors().begin(), r.descriptors().end(), [](double d) { return std::isinf(d); })) {
    return Checked<Result>::refused("result for genome " + std::to_string(r.genome_id()) +
                                    ": a descriptor is infinite (NaN means undefined)");
  }
  return Checked<Result>::ok(Result{r.genome_id(), r.fitness(), r.steps(), r.stop(), r.worker_id(), r.eval_seconds(),
                                    r.error(), to_vector(r.descriptors())});
}

Decoded decode_hello(const pb::WorkerHello& h) {
  if (h.worker_id().empty() || h.worker_id().size() > 256) return refuse("hello: worker_id empty or too long");
  if (h.capacity() < 1 || h.capacity() > 4096) {
    return refuse("hello: capacity must be in [1, 4096], got " + std::to_string(h.capacity()));
  }
  return {Hello{h.protocol_version(), h.worker_id(), h.build(), h.capacity(), h.threads(), h.null_evaluation()}, {}};
}

Decoded decode_request(const pb::EvaluationRequest& r) {
  if (r.genomes_size() < 1 || static_cast<std::size_t>(r.genomes_size()) > kMaxBatch) {
    return refuse("request: " + std::to_string(r.genomes_size()) + " genomes, must be 1 to " +
                  std::to_string(kMaxBatch));
  }
  if (r.settings_id().size() > 64) return refuse("request: settings_id too long");
  Request request{r.run_id(), r.generation(), r.controller(), r.steps(), r.model_json(), r.settings_id(), {},
                  r.descriptors()};
  request.genomes.reserve(static_cast<std::size_t>(r.genomes_size()));
  for (const auto& g : r.genomes()) {
    if (static_cast<std::size_t>(g.genes_size()) > kMaxGenes) return refuse("request: too many genes");
    request.genomes.push_back(Genome{g.genome_id(), to_vector(g.genes())});
  }
  return {std::move(request), {}};
}

Decoded decode_result_batch(const pb::ResultBatch& b) {
  if (b.results_size() < 1 || static_cast<std::size_t>(b.results_size()) > kMaxBatch) {
    return refuse("result batch: " + std::to_string(b.results_size()) + " results, must be 1 to " +
                  std::to_string(kMaxBatch));
  }
  ResultBatch batch;
  batch.results.reserve(static_cast<std::size_t>(b.results_size()));
  for (const auto& r : b.results()) {
    Checked<Result> result = read_result(r);
    if (!result) return refuse("result batch: " + result.error);
    batch.results.push_back(std::move(*result.value));
  }
  return {std::move(batch), {}};
}

Decoded decode_client_batch(const pb::ClientBatch& b) {
  if (b.controller().size() > 64) return refuse("client batch: controller name too long");
  if (b.model_json().size() > kMaxMessageBytes) return refuse("client batch: model_json too long");
  return {ClientBatch{b.batch_id(), b.controller(), b.steps(), b.model_json(), b.genome_count(), to_vector(b.genes()),
                      b.descriptors()},
          {}};
}

Decoded decode_client_reply(const pb::ClientReply& r) {
  if (r.fitness_size() != r.steps_size() || r.fitness_size() != r.stop_size()) {
    return refuse("client reply: fitness, steps and stop differ in length");
  }
  if (r.descriptors_size() > 0 &&
      (r.fitness_size() == 0 || r.descriptors_size() % r.fitness_size() != 0 ||
       static_cast<std::size_t>(r.descriptors_size() / r.fitness_size()) > kMaxDescriptors)) {
    return refuse("client reply: " + std::to_string(r.descriptors_size()) + " descriptors for " +
                  std::to_string(r.fitness_size()) + " genomes");
  }
  return {ClientReply{r.batch_id(), r.error(), to_vector(r.fitness()), {r.steps().begin(), r.steps().end()},
                      {r.stop().begin(), r.stop().end()}, r.cache_hits(), to_vector(r.descriptors())},
          {}};
}

Decoded decode_progress_reply(const pb::ProgressReply& p) {
  ProgressReply reply{p.run_id(), p.controller(), p.generation(), p.generations(), p.best_fitness(),
                      p.mean_fitness(), p.median_fitness(), p.evaluations_done(), p.evaluations_per_second(),
                      p.workers_connected(), p.elapsed_seconds(), p.remaining_seconds(), p.state(),
                      to_vector(p.best_genes()), p.evaluations_in_flight(), p.evaluations_queued()};
  for (const auto& g : p.history()) {
    reply.history.push_back({.generation = g.generation(), .best = g.best(), .mean = g.mean(), .median = g.median(),
                             .worst = g.worst(), .evaluations = g.evaluations(), .cache_hits = g.cache_hits(),
                             .stops = {g.stops().begin(), g.stops().end()}, .diversity = g.diversity(),
                             .distinct = g.distinct(), .island_best = to_vector(g.island_best()),
                             .migration = g.migration()});
  }
  for (const auto& w : p.workers()) {
    reply.workers.push_back({.worker_id = w.worker_id(), .threads = w.threads(), .capacity = w.capacity(),
                             .evaluations_done = w.evaluations_done(), .evaluations_per_second = w.evaluations_per_second(),
                             .in_flight = w.in_flight(), .seconds_since_heard = w.seconds_since_heard()});
  }
  reply.stop_reasons.assign(p.stop_reasons().begin(), p.stop_reasons().end());
  reply.generation_best_json = p.generation_best_json();
  return {std::move(reply), {}};
}

// Protobuf prints its own complaints (e.g. invalid UTF-8 in a string field) straight to stderr;
// a hostile peer could flood it. They go to the log at debug level instead: the refusal that
// follows is logged (rate-limited) by whoever received the message.
void route_protobuf_logs() {
  static std::once_flag once;
  std::call_once(once, [] {
    google::protobuf::SetLogHandler([](google::protobuf::LogLevel, const char* file, int line, const std::string& text) {
      log::get()->debug("protobuf {}:{}: {}", file, line, text);
    });
  });
}

}  // namespace

std::string encode(const Message& message) {
  pb::Envelope envelope;
  envelope.set_protocol_version(kProtocolVersion);
  std::visit(Encoder{envelope}, message);
  return envelope.SerializeAsString();
}

Decoded decode(std::string_view bytes, std::size_t max_bytes) {
  route_protobuf_logs();
  if (bytes.size() > max_bytes) {
    return refuse("oversized message: " + std::to_string(bytes.size()) + " bytes, limit " + std::to_string(max_bytes));
  }
  pb::Envelope envelope;
  if (!envelope.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return refuse("malformed message: not a bipedevo.v2.Envelope (" + std::to_string(bytes.size()) + " bytes)");
  }
  if (envelope.protocol_version() != kProtocolVersion) {
    return refuse("wrong protocol version " + std::to_string(envelope.protocol_version()) + ", expected " +
                  std::to_string(kProtocolVersion));
  }
  switch (envelope.body_case()) {
    case pb::Envelope::kHello:
      return decode_hello(envelope.hello());
    case pb::Envelope::kRequest:
      return decode_request(envelope.request());
    case pb::Envelope::kResult: {
      Checked<Result> result = read_result(envelope.result());
      if (!result) return refuse(std::move(result.error));
      return {std::move(*result.value), {}};
    }
    case pb::Envelope::kResultBatch:
      return decode_result_batch(envelope.result_batch());
    case pb::Envelope::kHeartbeat:
      return {Heartbeat{envelope.heartbeat().worker_id()}, {}};
    case pb::Envelope::kProgressRequest: {
      const auto& r = envelope.progress_request();
      return {ProgressRequest{.include_best_genome = r.include_best_genome(), .include_history = r.include_history(),
                              .history_from = r.history_from(), .include_workers = r.include_workers(),
                              .include_generation_best = r.include_generation_best(),
                              .generation_best = r.generation_best()},
              {}};
    }
    case pb::Envelope::kProgressReply:
      return decode_progress_reply(envelope.progress_reply());
    case pb::Envelope::kReject:
      return {Reject{envelope.reject().reason()}, {}};
    case pb::Envelope::kClientBatch:
      return decode_client_batch(envelope.client_batch());
    case pb::Envelope::kClientReply:
      return decode_client_reply(envelope.client_reply());
    case pb::Envelope::kClientCancel: {
      const auto& ids = envelope.client_cancel().batch_ids();
      return {ClientCancel{{ids.begin(), ids.end()}}, {}};
    }
    case pb::Envelope::BODY_NOT_SET:
      break;
  }
  return refuse("message has no body (or a body this version does not know)");
}

std::string kind(const Message& message) {
  static constexpr const char* kNames[] = {"hello",        "request",      "result",       "heartbeat",
                                           "progress_request", "progress_reply", "reject",   "result_batch",
                                           "client_batch", "client_reply", "client_cancel"};
  return kNames[message.index()];
}

}  // namespace bipedevo::wire
