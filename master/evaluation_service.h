// The master as an evaluation service (bipedevo-master --serve): clients (any optimizer;
// python/bipedevo/client.py from Python) send batches of genomes with their own settings on a
// ROUTER socket of their own; each batch becomes a job of the one dispatcher, which leases it to
// the workers with everything the GA path has (credit, heartbeats, re-dispatch, verification,
// CURVE), and the client gets one reply per batch with the results in its order.
//
// Clients heartbeat while they wait (any message counts); one silent for the heartbeat timeout is
// taken to be gone and its batches are cancelled. A bad batch is refused whole, with a reason;
// nothing a client sends stops the service or touches another client's batches.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <zmq.hpp>

#include "common/net/wire_codec.h"
#include "common/util/logging.h"
#include "master/zmq_dispatcher.h"

namespace bipedevo {

struct ServiceConfig {
  std::string bind = "tcp://127.0.0.1:5557";
  int heartbeat_timeout_ms = wire::kHeartbeatTimeoutMs;
  std::string curve_secret_key;  // non-empty: CURVE server (a CurveAuthenticator must exist)
  bool cache = true;             // answer a genome evaluated before under the same settings from memory
};

// What the service has refused and served, for logs and tests.
struct ServiceCounters {
  std::uint64_t batches_served = 0;
  std::uint64_t batches_refused = 0;
  std::uint64_t batches_cancelled = 0;  // by the client, or because it went silent
  std::uint64_t messages_refused = 0;   // not decodable, or not a client's message
  std::uint64_t cache_hits = 0;
  std::uint64_t replies_dropped = 0;    // to a client that does not read them (or is gone)
};

class EvaluationService {
 public:
  // A client may have this many batches in flight (more are refused until replies arrive).
  static constexpr std::size_t kMaxBatchesPerClient = 64;
  // Results kept for the cache (oldest forgotten first).
  static constexpr std::size_t kCacheEntries = 200'000;

  // Binds at once; throws std::runtime_error naming the endpoint if it cannot.
  EvaluationService(zmq::context_t& context, ServiceConfig config, ZmqDispatcher& dispatcher,
                    const std::atomic<bool>& stop_requested);

  [[nodiscard]] std::string endpoint() const;
  // Serves until a stop is requested.
  void run();
  [[nodiscard]] const ServiceCounters& counters() const { return counters_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Batch {
    ZmqDispatcher::JobId job = 0;  // 0: nothing left to evaluate (all from the cache)
    std::string settings_id;
    wire::ClientReply reply;            // sized to the batch; cache hits filled in
    std::vector<std::size_t> job_slot;  // for each genome of the batch, its task in the job
    std::vector<std::string> keys;      // cache keys of the job's tasks
  };
  struct Client {
    std::string name;  // for logs: the identity in hex
    Clock::time_point last_seen;
    std::map<std::uint64_t, Batch> batches;
  };

  void receive();
  void handle(const std::string& identity, const std::string& payload);
  void on_batch(const std::string& identity, Client& client, wire::ClientBatch& batch);
  void refuse(const std::string& identity, Client& client, std::uint64_t batch_id, const std::string& why);
  void reply_finished();
  void drop_silent();
  void cancel(Client& client, std::uint64_t batch_id);
  void send(const std::string& identity, const wire::Message& message);
  void remember(const std::string& key, const EvaluationResult& result);

  ServiceConfig config_;
  ZmqDispatcher& dispatcher_;
  const std::atomic<bool>& stop_requested_;
  zmq::socket_t router_;
  std::map<std::string, Client> clients_;
  std::uint64_t next_genome_id_ = 1;
  std::unordered_map<std::string, EvaluationResult> cache_;
  std::deque<std::string> cache_order_;
  ServiceCounters counters_;
  Clock::time_point last_silence_check_ = Clock::now();
  log::Throttle throttle_;
};

}  // namespace bipedevo
