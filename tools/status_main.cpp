// bipedevo-status: asks a running master for its progress and prints a table or JSON.
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "common/net/curve.h"
#include "common/net/wire_codec.h"
#include "tools/progress_json.h"

namespace {

// The reply as lines for a person.
void print_text(const bipedevo::wire::ProgressReply& p) {
  std::cout << fmt::format("run          {} ({})\n", p.run_id, p.controller)
            << fmt::format("state        {}\n", p.state)
            << fmt::format("generation   {} / {}\n", p.generation, p.generations)
            << fmt::format("fitness      best {:.3f}  mean {:.3f}  median {:.3f}\n", p.best_fitness, p.mean_fitness,
                           p.median_fitness)
            << fmt::format("evaluations  {} done, {:.1f}/s, {} in flight, {} queued\n", p.evaluations_done,
                           p.evaluations_per_second, p.evaluations_in_flight, p.evaluations_queued)
            << fmt::format("workers      {}\n", p.workers_connected)
            << fmt::format("time         {:.0f} s elapsed, {}\n", p.elapsed_seconds,
                           p.remaining_seconds < 0 ? std::string("remaining unknown")
                                                   : fmt::format("{:.0f} s remaining", p.remaining_seconds));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bipedevo-status: progress of a running bipedevo-master"};
  std::string endpoint = "tcp://127.0.0.1:5556";
  bool json = false, genes = false;
  int timeout_ms = 3000;
  app.add_option("--connect", endpoint, "the master's --status-bind endpoint (default tcp://127.0.0.1:5556)");
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--best-genome", genes, "include the best genome's genes");
  app.add_option("--timeout-ms", timeout_ms, "give up after this long (default 3000)");
  std::string server_key, secret_key;
  app.add_option("--curve-server-key", server_key, "CURVE: the master's public key file");
  app.add_option("--curve-secret-key", secret_key, "CURVE: this client's secret key file");
  CLI11_PARSE(app, argc, argv);

  zmq::context_t context;
  zmq::socket_t socket(context, zmq::socket_type::req);
  socket.set(zmq::sockopt::linger, 0);
  try {
    if (server_key.empty() != secret_key.empty()) {
      throw std::invalid_argument("CURVE needs both --curve-server-key and --curve-secret-key");
    }
    if (!server_key.empty()) {
      bipedevo::make_curve_client(socket, bipedevo::read_curve_key(server_key), bipedevo::read_curve_key(secret_key));
    }
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-status: " << error.what() << "\n";
    return 2;
  }
  try {
    socket.connect(endpoint);
  } catch (const zmq::error_t& error) {
    std::cerr << "bipedevo-status: cannot connect to " << endpoint << ": " << error.what() << "\n";
    return 2;
  }
  socket.send(zmq::buffer(bipedevo::wire::encode(bipedevo::wire::ProgressRequest{genes})), zmq::send_flags::none);
  std::vector<zmq::pollitem_t> items{{socket.handle(), 0, ZMQ_POLLIN, 0}};
  zmq::poll(items, std::chrono::milliseconds(timeout_ms));
  zmq::message_t message;
  if (!(items[0].revents & ZMQ_POLLIN) || !socket.recv(message, zmq::recv_flags::dontwait)) {
    std::cerr << "bipedevo-status: no answer from " << endpoint << " within " << timeout_ms << " ms\n";
    return 1;
  }
  const auto decoded = bipedevo::wire::decode(message.to_string_view());
  const auto* reply = decoded.value ? std::get_if<bipedevo::wire::ProgressReply>(&*decoded.value) : nullptr;
  if (reply == nullptr) {
    std::cerr << "bipedevo-status: unexpected answer from " << endpoint << ": "
              << (decoded.value ? bipedevo::wire::kind(*decoded.value) : decoded.error) << "\n";
    return 1;
  }
  if (json) {
    std::cout << bipedevo::progress_json(*reply, true).dump() << "\n";
  } else {
    print_text(*reply);
  }
  return 0;
}
