#include "master/status_server.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <zmq_addon.hpp>

#include "common/net/curve.h"
#include "common/net/zmq_poll.h"
#include "common/util/logging.h"

namespace bipedevo {
namespace {

// The generation's best genome file as the run wrote it, or "" when it is not there.
std::string generation_best_json(const std::filesystem::path& out, std::uint32_t generation) {
  std::ifstream in(out / "generations" / fmt::format("{:04d}.json", generation), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return in ? text.str() : "";
}

}  // namespace

wire::ProgressReply progress_reply(const ProgressBoard& board, const Evaluator& evaluator,
                                   const wire::ProgressRequest& request) {
  const EvaluatorCounters counters = evaluator.counters();
  wire::ProgressReply p;
  std::filesystem::path out;
  std::size_t generations_done = 0;
  {
    const std::lock_guard lock(board.mutex);
    const ProgressFigures figures = progress_figures(board, counters);
    // Evaluating with no worker connected is waiting, also before the dispatcher's first snapshot.
    const bool waiting = counters.waiting_for_workers ||
                         (board.state == RunPhase::kEvaluating && counters.workers_connected == 0);
    p = wire::ProgressReply{.run_id = board.run_id,
                            .controller = board.controller,
                            .generation = static_cast<std::uint32_t>(board.generation),
                            .generations = static_cast<std::uint32_t>(board.generations),
                            .best_fitness = board.best,
                            .mean_fitness = board.mean,
                            .median_fitness = board.median,
                            .evaluations_done = figures.evaluations_done,
                            .evaluations_per_second = figures.evaluations_per_second,
                            .workers_connected = counters.workers_connected,
                            .elapsed_seconds = figures.elapsed_seconds,
                            .remaining_seconds = figures.remaining_seconds,
                            .state = to_string(waiting ? RunPhase::kWaitingForWorkers : board.state),
                            .best_genes = request.include_best_genome ? board.best_genes : std::vector<double>{},
                            .evaluations_in_flight = counters.in_flight,
                            .evaluations_queued = counters.queued};
    if (request.include_history) {
      for (int i = 0; i < board.stop_reasons; ++i) p.stop_reasons.push_back(to_string(static_cast<StopReason>(i)));
      std::size_t island_values = 0;
      for (std::size_t g = request.history_from; g < board.history.size() && p.history.size() < wire::kMaxHistoryRows; ++g) {
        const GenerationRow& row = board.history[g];
        island_values += row.island_best.size();
        if (!p.history.empty() && island_values > wire::kMaxIslandValues) break;
        const GenerationStats& s = row.stats;
        p.history.push_back({.generation = static_cast<std::uint32_t>(s.generation), .best = s.best, .mean = s.mean,
                             .median = s.median, .worst = s.worst,
                             .evaluations = static_cast<std::uint32_t>(s.evaluations),
                             .cache_hits = static_cast<std::uint32_t>(s.cache_hits),
                             .stops = {s.stops.begin(), s.stops.end()}, .diversity = row.diversity,
                             .distinct = static_cast<std::uint32_t>(row.distinct), .island_best = row.island_best,
                             .migration = row.migration});
      }
    }
    out = board.out;
    generations_done = board.history.size();
  }
  if (request.include_workers) {
    p.workers = evaluator.workers();
    if (p.workers.size() > wire::kMaxWorkerRows) p.workers.resize(wire::kMaxWorkerRows);
  }
  if (request.include_generation_best && request.generation_best < generations_done) {
    p.generation_best_json = generation_best_json(out, request.generation_best);
  }
  return p;
}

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
  endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
  log::get()->info("progress requests answered on {}", endpoint_);
  thread_ = std::jthread([this](const std::stop_token& stop) { serve(stop); });
}

void StatusServer::serve(const std::stop_token& stop) {
  while (!stop.stop_requested()) {
    std::vector<zmq::pollitem_t> items{{socket_.handle(), 0, ZMQ_POLLIN, 0}};
    poll_interruptible(items, std::chrono::milliseconds(100));
    if (items[0].revents & ZMQ_POLLIN) answer_waiting();
  }
}

void StatusServer::answer_waiting() {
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
      reply = progress_reply(board_, evaluator_, *request);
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
