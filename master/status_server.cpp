#include "master/status_server.h"

#include <zmq_addon.hpp>

#include "common/net/curve.h"
#include "common/util/logging.h"
#include "common/net/wire_codec.h"

namespace bipedevo {

StatusServer::StatusServer(zmq::context_t& context, const std::string& endpoint, const ProgressBoard& board,
                           const Evaluator& evaluator, const std::string& curve_secret_key)
    : socket_(context, zmq::socket_type::router), board_(board), evaluator_(evaluator) {
  if (!curve_secret_key.empty()) make_curve_server(socket_, curve_secret_key);
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(wire::kMaxMessageBytes));
  socket_.set(zmq::sockopt::sndhwm, 1000);
  socket_.set(zmq::sockopt::rcvhwm, 1000);
  try {
    socket_.bind(endpoint);
  } catch (const zmq::error_t& error) {
    throw std::runtime_error("cannot bind status endpoint " + endpoint + ": " + error.what());
  }
  log::get()->info("progress requests answered on {}", this->endpoint());
}

std::string StatusServer::endpoint() const { return socket_.get(zmq::sockopt::last_endpoint); }

void StatusServer::on_readable() {
  for (;;) {
    std::vector<zmq::message_t> frames;
    if (!zmq::recv_multipart(socket_, std::back_inserter(frames), zmq::recv_flags::dontwait)) return;
    // [identity, (empty delimiter from REQ,) payload]
    if (frames.size() < 2 || frames.size() > 3 || (frames.size() == 3 && frames[1].size() != 0)) {
      ++refused_;
      if (throttle_.allow()) log::get()->warn("status socket: refused a message of {} frames", frames.size());
      continue;
    }
    const wire::Decoded decoded = wire::decode(frames.back().to_string_view());
    const auto* request = decoded.value ? std::get_if<wire::ProgressRequest>(&*decoded.value) : nullptr;
    wire::Message reply;
    if (request == nullptr) {
      ++refused_;
      const std::string why = decoded.value ? "expected a progress request, got " + wire::kind(*decoded.value)
                                              : decoded.error;
      if (throttle_.allow()) log::get()->warn("status socket: refused a message: {}", why);
      reply = wire::Reject{why};
    } else {
      const EvaluatorCounters counters = evaluator_.counters();
      const ProgressFigures figures = progress_figures(board_, counters);
      wire::ProgressReply p{.run_id = board_.run_id,
                            .controller = board_.controller,
                            .generation = static_cast<std::uint32_t>(board_.generation),
                            .generations = static_cast<std::uint32_t>(board_.generations),
                            .best_fitness = board_.best,
                            .mean_fitness = board_.mean,
                            .median_fitness = board_.median,
                            .evaluations_done = figures.evaluations_done,
                            .evaluations_per_second = figures.evaluations_per_second,
                            .workers_connected = counters.workers_connected,
                            .elapsed_seconds = figures.elapsed_seconds,
                            .remaining_seconds = figures.remaining_seconds,
                            .state = to_string(counters.waiting_for_workers ? RunPhase::kWaitingForWorkers : board_.state),
                            .best_genes = request->include_best_genome ? board_.best_genes : std::vector<double>{},
                            .evaluations_in_flight = counters.in_flight,
                            .evaluations_queued = counters.queued};
      reply = p;
    }
    std::vector<zmq::message_t> out;
    out.emplace_back(frames[0].data(), frames[0].size());
    if (frames.size() == 3) out.emplace_back();
    out.emplace_back(wire::encode(reply));
    try {
      zmq::send_multipart(socket_, out, zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {
      // The client went away; nothing to do.
    }
  }
}

}  // namespace bipedevo
