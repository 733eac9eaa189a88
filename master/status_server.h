// Answers ProgressRequests on the master's status endpoint (ROUTER; clients use REQ or DEALER,
// see proto/README.md) from a thread of its own, so that it answers at every moment of a run:
// during a generation, between generations, under --local-threads. It reads the progress board
// (under its mutex) and the evaluator's thread-safe counters. Read-only: nothing a client sends
// changes the run.
#pragma once

#include <atomic>
#include <thread>

#include <zmq.hpp>

#include "common/net/wire_codec.h"
#include "common/util/logging.h"
#include "master/evaluator.h"
#include "master/progress.h"

namespace bipedevo {

class StatusServer {
 public:
  // Binds at once and starts answering; throws std::runtime_error naming the endpoint if it
  // cannot bind.
  StatusServer(zmq::context_t& context, const std::string& endpoint, const ProgressBoard& board,
               const Evaluator& evaluator, const std::string& curve_secret_key = "");
  StatusServer(const StatusServer&) = delete;
  StatusServer& operator=(const StatusServer&) = delete;
  [[nodiscard]] const std::string& endpoint() const { return endpoint_; }
  [[nodiscard]] const std::atomic<std::uint64_t>& refused() const { return refused_; }

 private:
  void serve(const std::stop_token& stop);
  void answer_waiting();
  [[nodiscard]] wire::ProgressReply reply_to(const wire::ProgressRequest& request) const;

  zmq::socket_t socket_;  // used by thread_ only, once it runs
  std::string endpoint_;
  const ProgressBoard& board_;
  const Evaluator& evaluator_;
  std::atomic<std::uint64_t> refused_{0};
  log::Throttle throttle_;
  std::jthread thread_;  // last: stops and joins before the members it uses go
};

// The reply to `request` from the board and the evaluator's counters (the status server's, and
// the test's).
[[nodiscard]] wire::ProgressReply progress_reply(const ProgressBoard& board, const Evaluator& evaluator,
                                                 const wire::ProgressRequest& request);

}  // namespace bipedevo
