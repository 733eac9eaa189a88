// The one codec of the wire contract (proto/bipedevo/v2): plain C++ messages in, bytes out, and
// back, with every received message validated before anyone acts on it. Only wire_codec.cpp
// includes the generated protobuf header.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/util/checked.h"

namespace bipedevo::wire {

inline constexpr std::uint32_t kProtocolVersion = 2;
// Anything larger is refused unparsed (a request of 64 genomes of 72 genes with its settings
// is ~40 KiB).
inline constexpr std::size_t kMaxMessageBytes = 64 * 1024;
inline constexpr std::size_t kMaxGenes = 1024;
// The heartbeat rules' defaults (proto/README.md): each side heartbeats this often, and takes a
// peer silent this long to be gone.
inline constexpr int kHeartbeatIntervalMs = 1000;
inline constexpr int kHeartbeatTimeoutMs = 5000;
// Genomes per request, results per batch.
inline constexpr std::size_t kMaxBatch = 64;
// Settings texts a worker keeps by digest (the newest received; a text received again is newest).
inline constexpr std::size_t kSettingsKept = 8;

struct Hello {
  std::uint32_t protocol_version = kProtocolVersion;
  std::string worker_id;
  std::string build;
  std::uint32_t capacity = 1;
  std::uint32_t threads = 1;
  bool null_evaluation = false;  // a benchmark worker: answers without simulating
};

struct Genome {
  std::uint64_t genome_id = 0;
  std::vector<double> genes;
};

struct Request {
  std::string run_id;
  std::uint32_t generation = 0;
  std::string controller;
  std::uint32_t steps = 0;
  std::string model_json;   // empty when settings_id names settings sent earlier on the connection
  std::string settings_id;  // digest_hex(model_json)
  std::vector<Genome> genomes;
  bool descriptors = false;  // results carry the gait descriptors
};

// More than a result could carry: room for descriptors later versions add.
inline constexpr std::size_t kMaxDescriptors = 64;

struct Result {
  std::uint64_t genome_id = 0;
  double fitness = 0;
  std::uint32_t steps = 0;
  std::string stop;
  std::string worker_id;
  double eval_seconds = 0;
  std::string error;  // non-empty: the worker could not evaluate the request
  // Empty, or kGaitDescriptorCount values (common/sim/evaluation.h), each finite or NaN.
  std::vector<double> descriptors;
};

struct ResultBatch {
  std::vector<Result> results;
};

struct Heartbeat {
  std::string worker_id;
};

struct ProgressRequest {
  bool include_best_genome = false;
  bool include_history = false;
  std::uint32_t history_from = 0;
  bool include_workers = false;
  bool include_generation_best = false;
  std::uint32_t generation_best = 0;
};

// The most GenerationSummary / WorkerSummary rows one reply carries (replies stay well under
// kMaxMessageBytes; ask again for the rest of the history; workers_connected counts them all).
inline constexpr std::size_t kMaxHistoryRows = 400;
inline constexpr std::size_t kMaxWorkerRows = 256;

struct GenerationSummary {
  std::uint32_t generation = 0;
  double best = 0, mean = 0, median = 0, worst = 0;
  std::uint32_t evaluations = 0;
  std::uint32_t cache_hits = 0;
  std::vector<std::uint32_t> stops;
  double diversity = 0;
  std::uint32_t distinct = 0;
  std::vector<double> island_best;  // a run of islands: by island
  bool migration = false;
};
// The most island_best values one reply carries over its history rows (at least one row goes).
inline constexpr std::size_t kMaxIslandValues = 2048;

struct WorkerSummary {
  std::string worker_id;
  std::uint32_t threads = 0;
  std::uint32_t capacity = 0;
  std::uint64_t evaluations_done = 0;
  double evaluations_per_second = 0;
  std::uint32_t in_flight = 0;
  double seconds_since_heard = 0;
};

struct ProgressReply {
  std::string run_id;
  std::string controller;
  std::uint32_t generation = 0;
  std::uint32_t generations = 0;
  double best_fitness = 0;
  double mean_fitness = 0;
  double median_fitness = 0;
  std::uint64_t evaluations_done = 0;
  double evaluations_per_second = 0;
  std::uint32_t workers_connected = 0;
  double elapsed_seconds = 0;
  double remaining_seconds = -1;
  std::string state;
  std::vector<double> best_genes;
  std::uint64_t evaluations_in_flight = 0;
  std::uint64_t evaluations_queued = 0;
  std::vector<GenerationSummary> history;
  std::vector<WorkerSummary> workers;
  std::vector<std::string> stop_reasons;
  std::string generation_best_json;
};

struct Reject {
  std::string reason;
};

// The evaluation service's client socket allows larger messages: a batch of up to
// kMaxClientGenomes genomes of at most 76 genes fits.
inline constexpr std::size_t kMaxClientMessageBytes = 32 * 1024 * 1024;
inline constexpr std::size_t kMaxClientGenomes = 50'000;

struct ClientBatch {
  std::uint64_t batch_id = 0;
  std::string controller;
  std::uint32_t steps = 0;
  std::string model_json;
  std::uint32_t genome_count = 0;
  std::vector<double> genes;  // genome after genome
  bool descriptors = false;   // the reply carries each genome's gait descriptors
};

struct ClientReply {
  std::uint64_t batch_id = 0;
  std::string error;  // non-empty: refused
  std::vector<double> fitness;
  std::vector<std::uint32_t> steps;
  std::vector<std::string> stop;
  std::uint32_t cache_hits = 0;
  std::vector<double> descriptors;  // genome after genome, when asked for
};

struct ClientCancel {
  std::vector<std::uint64_t> batch_ids;
};

using Message = std::variant<Hello, Request, Result, Heartbeat, ProgressRequest, ProgressReply, Reject, ResultBatch,
                             ClientBatch, ClientReply, ClientCancel>;

// Bytes of one Envelope.
[[nodiscard]] std::string encode(const Message& message);

// A decoded message, or why the bytes were refused (larger than `max_bytes`, not protobuf,
// wrong protocol version, no body, a field out of its allowed range).
using Decoded = Checked<Message>;
[[nodiscard]] Decoded decode(std::string_view bytes, std::size_t max_bytes = kMaxMessageBytes);

// "hello", "request", ... for logs.
[[nodiscard]] std::string kind(const Message& message);

}  // namespace bipedevo::wire
