// bipedevo-dashboard's parts: the watch over a master's status socket (a thread that polls it,
// keeps every generation's summary it has seen, and notices when the master goes away and comes
// back) and the read-only HTTP server of the page, its JSON and the replays, and of a folder of
// finished runs to browse.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "common/net/wire_codec.h"

namespace bipedevo {

struct WatchConfig {
  std::string endpoint;            // the master's --status-bind
  std::string curve_server_key;    // CURVE: the master's public key (text), or empty
  std::string curve_secret_key;    // CURVE: this client's secret key (text)
  std::chrono::milliseconds poll{500};
  std::chrono::milliseconds timeout{2000};
};

// Asks the master for its progress every `poll`, from a thread of its own.
class MasterWatch {
 public:
  MasterWatch(zmq::context_t& context, WatchConfig config);
  MasterWatch(const MasterWatch&) = delete;
  MasterWatch& operator=(const MasterWatch&) = delete;

  // {reachable, seconds_since_contact, progress, workers, history_length, error}
  [[nodiscard]] nlohmann::json status() const;
  // History from generation `from` on (at most `limit` rows), as columns.
  [[nodiscard]] nlohmann::json history(std::size_t from, std::size_t limit) const;
  // One question to the master on a socket of its own (any thread); nullopt when it does not
  // answer within the timeout. Throws std::runtime_error for an answer that is not a reply.
  [[nodiscard]] std::optional<wire::ProgressReply> ask(const wire::ProgressRequest& request) const;

 private:
  void run(const std::stop_token& stop);
  void take(wire::ProgressReply reply);
  [[nodiscard]] zmq::socket_t make_socket() const;

  zmq::context_t& context_;
  WatchConfig config_;
  mutable std::mutex mutex_;
  std::optional<wire::ProgressReply> last_;  // without its history rows
  std::vector<wire::GenerationSummary> history_;
  std::vector<std::string> stop_reasons_;
  std::chrono::steady_clock::time_point last_contact_{};
  bool reachable_ = false;
  std::string error_;
  std::jthread thread_;  // last
};

struct DashboardConfig {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::filesystem::path run;  // the run's folder, if given: replays read generations/ there, and
                              // a MAP-Elites run's archive.json, qd.csv and elites/
  std::filesystem::path runs;  // a folder of runs to browse, if given (run_browser.h): /runs lists
                               // them, draws any from its files and replays its bests
};

// Serves the dashboard until stop() (from another thread); throws std::runtime_error if it
// cannot bind. WATCH: the live master's, or null (browsing config.runs only).
class DashboardServer {
 public:
  DashboardServer(MasterWatch* watch, DashboardConfig config);
  ~DashboardServer();
  // Binds; returns the port (config.port 0: one the system chose).
  int bind();
  void serve();  // blocks
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bipedevo
