// Answers ProgressRequests on the master's status endpoint (ROUTER; clients use REQ or DEALER,
// see proto/README.md). Read-only: nothing a client sends changes the run.
#pragma once

#include <zmq.hpp>

#include "common/util/logging.h"
#include "master/evaluator.h"
#include "master/progress.h"
#include "master/zmq_dispatcher.h"

namespace bipedevo {

class StatusServer final : public PollParticipant {
 public:
  // Binds at once; throws std::runtime_error naming the endpoint if it cannot.
  StatusServer(zmq::context_t& context, const std::string& endpoint, const ProgressBoard& board,
               const Evaluator& evaluator, const std::string& curve_secret_key = "");
  zmq::socket_t& socket() override { return socket_; }
  void on_readable() override;
  [[nodiscard]] std::string endpoint() const;
  [[nodiscard]] std::uint64_t refused() const { return refused_; }

 private:
  zmq::socket_t socket_;
  const ProgressBoard& board_;
  const Evaluator& evaluator_;
  std::uint64_t refused_ = 0;
  log::Throttle throttle_;
};

}  // namespace bipedevo
