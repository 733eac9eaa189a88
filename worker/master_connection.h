// One DEALER connection to the master (proto/README.md): hello, heartbeats, and reconnection
// with back-off when the master goes silent. It reads what the master sends and hands on the
// requests; what to do with them is the caller's.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "common/net/wire_codec.h"
#include "common/util/logging.h"
#include "worker/worker_config.h"

namespace bipedevo {

class MasterConnection {
 public:
  using Clock = std::chrono::steady_clock;
  // `process_id` is host:pid; `slot` tells connections of one process apart ("" or ":k").
  MasterConnection(zmq::context_t& context, const WorkerConfig& config, std::string process_id, std::string slot);

  // Connects and says hello. Throws std::invalid_argument naming a malformed endpoint.
  void open();
  [[nodiscard]] bool is_open() const { return dealer_.has_value(); }
  [[nodiscard]] zmq::socket_t& socket() { return *dealer_; }
  [[nodiscard]] const std::string& id() const { return id_; }

  // The requests the master sent since the last call; a Reject is answered with a new hello.
  std::vector<wire::Request> drain();
  // Heartbeats the master; closes the connection when the master has been silent too long
  // (returns true then) and reopens it after the back-off.
  bool keep_alive(Clock::time_point now, bool may_reconnect);
  void send(const wire::Message& message);
  // Results in ResultBatch messages of a bounded size.
  void send_results(std::vector<wire::Result>& results);

 private:
  void say_hello();

  zmq::context_t& context_;
  const WorkerConfig& config_;
  std::string process_id_;
  std::string slot_;
  std::string id_;
  std::optional<zmq::socket_t> dealer_;
  int count_ = 0;
  int backoff_ms_ = 0;
  Clock::time_point reconnect_at_{};
  Clock::time_point last_heard_{};
  Clock::time_point last_heartbeat_{};
  bool ever_heard_ = false;  // from any master, since this process started
  log::Throttle throttle_;
};

}  // namespace bipedevo
