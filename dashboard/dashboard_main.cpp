// bipedevo-dashboard: a live page of a running master (fitness, stop reasons and diversity per
// generation, throughput, ETA, workers), fed by its status socket; a generation's best opens in
// the 3D replay. With --runs DIR, also (or only) a browser of the runs under DIR, drawn from their
// files. Read-only, on loopback by default (docs/SEEING.md).
#include <csignal>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/net/curve.h"
#include "common/util/logging.h"
#include "dashboard/dashboard.h"

namespace {

// "HOST:PORT" (IPv6 as [ADDR]:PORT); throws std::invalid_argument naming the problem.
bipedevo::DashboardConfig parse_bind(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw std::invalid_argument("--http-bind must be HOST:PORT (e.g. 127.0.0.1:8080), got '" + text + "'");
  }
  std::string host = text.substr(0, colon);
  if (host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  const std::string port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoi(port) > 65535) {
    throw std::invalid_argument("--http-bind's port must be a number in [0, 65535], got '" + port + "'");
  }
  return {.host = host, .port = std::stoi(port)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bipedevo-dashboard: a live, read-only web page of a running bipedevo-master"};
  bipedevo::WatchConfig watch{.endpoint = "tcp://127.0.0.1:5556"};
  std::string bind = "127.0.0.1:8080", run, runs, server_key, secret_key, log_level = "info";
  int poll_ms = 500, timeout_ms = 2000;
  app.add_option("--connect", watch.endpoint, "the master's --status-bind endpoint")->default_str(watch.endpoint);
  app.add_option("--http-bind", bind, "HOST:PORT to serve the page on (port 0: any free one)")->default_str(bind);
  app.add_option("--run", run, "the run's output folder: replays read its generations/ (else they ask the master); "
                              "a MAP-Elites run's archive and elites are read there");
  app.add_option("--runs", runs, "a folder of runs to browse at /runs (every run folder under it, finished or live, "
                                "drawn from its files); without --connect, the only thing served");
  app.add_option("--poll-ms", poll_ms, "ask the master this often")->default_str("500")->check(CLI::Range(50, 60000));
  app.add_option("--timeout-ms", timeout_ms, "the master is unreachable after this long without an answer")
      ->default_str("2000")
      ->check(CLI::Range(50, 60000));
  app.add_option("--curve-server-key", server_key, "CURVE: the master's public key file");
  app.add_option("--curve-secret-key", secret_key, "CURVE: this client's secret key file");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->default_str(log_level);
  CLI11_PARSE(app, argc, argv);

  bipedevo::DashboardConfig config;
  try {
    bipedevo::log::init("dashboard", bipedevo::log::level_from_string(log_level));
    config = parse_bind(bind);
    config.run = run;
    config.runs = runs;
    if (!runs.empty() && !std::filesystem::is_directory(runs)) throw std::invalid_argument("--runs " + runs + " is not a folder");
    if (!run.empty() && !std::filesystem::is_directory(std::filesystem::path(run) / "generations") &&
        !std::filesystem::exists(std::filesystem::path(run) / "config.json")) {
      throw std::invalid_argument("--run " + run + " is not a run folder (it has no generations/ nor config.json)");
    }
    if (server_key.empty() != secret_key.empty()) {
      throw std::invalid_argument("CURVE needs both --curve-server-key and --curve-secret-key");
    }
    if (!server_key.empty()) {
      watch.curve_server_key = bipedevo::read_curve_key(server_key);
      watch.curve_secret_key = bipedevo::read_curve_key(secret_key);
    }
    watch.poll = std::chrono::milliseconds(poll_ms);
    watch.timeout = std::chrono::milliseconds(timeout_ms);
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-dashboard: " << error.what() << "\n";
    return 2;
  }
  const std::atomic<bool>& stop_requested = bipedevo::stop_on_signals({SIGINT, SIGTERM});
  try {
    zmq::context_t context;
    // Browsing runs only, unless a master is named too.
    std::optional<bipedevo::MasterWatch> master;
    if (runs.empty() || app.count("--connect") > 0) master.emplace(context, watch);
    bipedevo::DashboardServer server(master ? &*master : nullptr, config);
    const int port = server.bind();
    const std::string host = config.host.find(':') != std::string::npos ? "[" + config.host + "]" : config.host;
    if (master) bipedevo::log::get()->info("dashboard of {} on http://{}:{}/", watch.endpoint, host, port);
    if (!runs.empty()) bipedevo::log::get()->info("runs of {} on http://{}:{}/runs", runs, host, port);
    std::jthread stopper([&](const std::stop_token& stop) {
      while (!stop.stop_requested() && !stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      server.stop();
    });
    server.serve();
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-dashboard: " << error.what() << "\n";
    return 1;
  }
}
