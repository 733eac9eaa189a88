#include "dashboard/dashboard.h"

#include "dashboard/run_browser.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/net/curve.h"
#include "common/replay/replay_file.h"
#include "common/sim/genome.h"
#include "common/sim/urdf_body.h"
#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "tools/progress_json.h"

// Last: it includes <resolv.h>, whose _res macro breaks Eigen's headers (included above).
#include <httplib.h>

namespace bipedevo::dashboard_assets {
// The dashboard's page script (dashboard/page/, bundled by esbuild and embedded at build time).
extern const char kDashboardScript[];
}  // namespace bipedevo::dashboard_assets

namespace bipedevo {
namespace {

nlohmann::json workers_json(const std::vector<wire::WorkerSummary>& workers) {
  nlohmann::json rows = nlohmann::json::array();
  for (const wire::WorkerSummary& w : workers) {
    const auto colon = w.worker_id.find(':');  // ids are host:pid[:connection]
    rows.push_back({{"id", w.worker_id},
                    {"host", colon == std::string::npos ? w.worker_id : w.worker_id.substr(0, colon)},
                    {"threads", w.threads},
                    {"capacity", w.capacity},
                    {"evaluations_done", w.evaluations_done},
                    {"evaluations_per_second", w.evaluations_per_second},
                    {"in_flight", w.in_flight},
                    {"seconds_since_heard", w.seconds_since_heard}});
  }
  return rows;
}

// A non-negative integer query parameter, or nullopt (absent or not a number).
std::optional<std::size_t> size_parameter(const httplib::Request& request, const char* name) {
  if (!request.has_param(name)) return std::nullopt;
  const std::string text = request.get_param_value(name);
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoul(text);
}

void send_error(httplib::Response& response, int status, const std::string& why) {
  response.status = status;
  response.set_content(nlohmann::json{{"error", why}}.dump(), "application/json");
}

// The page; MODE tells its script what to show ("live", "runs" or "replay").
std::string page(const std::string& title, const std::string& mode) {
  return fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title></head>\n"
      "<body><div id=\"app\" data-mode=\"{}\"></div><script src=\"/dashboard.js\"></script></body></html>\n",
      title, mode);
}

}  // namespace

MasterWatch::MasterWatch(zmq::context_t& context, WatchConfig config) : context_(context), config_(std::move(config)) {
  (void)make_socket();  // a bad endpoint or key fails here, not in the thread
  thread_ = std::jthread([this](const std::stop_token& stop) { run(stop); });
}

zmq::socket_t MasterWatch::make_socket() const {
  zmq::socket_t socket(context_, zmq::socket_type::req);
  socket.set(zmq::sockopt::linger, 0);
  if (!config_.curve_server_key.empty()) make_curve_client(socket, config_.curve_server_key, config_.curve_secret_key);
  try {
    socket.connect(config_.endpoint);
  } catch (const zmq::error_t& error) {
    throw std::runtime_error("cannot connect to " + config_.endpoint + ": " + error.what());
  }
  return socket;
}

std::optional<wire::ProgressReply> MasterWatch::ask(const wire::ProgressRequest& request) const {
  zmq::socket_t socket = make_socket();
  socket.send(zmq::buffer(wire::encode(request)), zmq::send_flags::none);
  std::vector<zmq::pollitem_t> items{{socket.handle(), 0, ZMQ_POLLIN, 0}};
  zmq::poll(items, config_.timeout);
  zmq::message_t message;
  if (!(items[0].revents & ZMQ_POLLIN) || !socket.recv(message, zmq::recv_flags::dontwait)) return std::nullopt;
  const wire::Decoded decoded = wire::decode(message.to_string_view());
  const auto* reply = decoded.value ? std::get_if<wire::ProgressReply>(&*decoded.value) : nullptr;
  if (reply == nullptr) {
    throw std::runtime_error("the master answered with " + (decoded.value ? wire::kind(*decoded.value) : decoded.error));
  }
  return *reply;
}

void MasterWatch::run(const std::stop_token& stop) {
  while (!stop.stop_requested()) {
    const auto started = std::chrono::steady_clock::now();
    wire::ProgressRequest request{.include_history = true, .include_workers = true};
    {
      const std::lock_guard lock(mutex_);
      request.history_from = static_cast<std::uint32_t>(history_.size());
    }
    try {
      if (auto reply = ask(request)) {
        take(std::move(*reply));
      } else {
        const std::lock_guard lock(mutex_);
        if (reachable_) log::get()->warn("master unreachable at {}", config_.endpoint);
        reachable_ = false;
        error_ = fmt::format("no answer from {} within {} ms", config_.endpoint, config_.timeout.count());
      }
    } catch (const std::exception& error) {
      const std::lock_guard lock(mutex_);
      reachable_ = false;
      error_ = error.what();
    }
    while (!stop.stop_requested() && std::chrono::steady_clock::now() - started < config_.poll) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

void MasterWatch::take(wire::ProgressReply reply) {
  const std::lock_guard lock(mutex_);
  if (!reachable_) log::get()->info("master at {} answers (run {})", config_.endpoint, reply.run_id);
  // Another run behind the same endpoint: start its history afresh.
  if (last_ && last_->run_id != reply.run_id) history_.clear();
  for (wire::GenerationSummary& row : reply.history) {
    if (row.generation == history_.size()) history_.push_back(std::move(row));
  }
  if (!reply.stop_reasons.empty()) stop_reasons_ = reply.stop_reasons;
  reply.history.clear();
  last_ = std::move(reply);
  last_contact_ = std::chrono::steady_clock::now();
  reachable_ = true;
  error_.clear();
}

nlohmann::json MasterWatch::status() const {
  const std::lock_guard lock(mutex_);
  nlohmann::json j = {{"reachable", reachable_},
                      {"endpoint", config_.endpoint},
                      {"history_length", history_.size()},
                      {"error", error_}};
  if (last_) {
    j["seconds_since_contact"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_contact_).count();
    j["progress"] = progress_json(*last_, false);
    j["workers"] = workers_json(last_->workers);
  }
  return j;
}

nlohmann::json MasterWatch::history(std::size_t from, std::size_t limit) const {
  const std::lock_guard lock(mutex_);
  nlohmann::json generation = nlohmann::json::array(), best = nlohmann::json::array(), mean = nlohmann::json::array(),
                 median = nlohmann::json::array(), worst = nlohmann::json::array(),
                 evaluations = nlohmann::json::array(), diversity = nlohmann::json::array(),
                 distinct = nlohmann::json::array(), island_best = nlohmann::json::array(),
                 migration = nlohmann::json::array();
  nlohmann::json stops = nlohmann::json::object();
  for (const std::string& reason : stop_reasons_) stops[reason] = nlohmann::json::array();
  for (std::size_t g = from; g < history_.size() && g < from + limit; ++g) {
    const wire::GenerationSummary& row = history_[g];
    generation.push_back(row.generation);
    best.push_back(number_or_null(row.best));
    mean.push_back(number_or_null(row.mean));
    median.push_back(number_or_null(row.median));
    worst.push_back(number_or_null(row.worst));
    evaluations.push_back(row.evaluations);
    diversity.push_back(number_or_null(row.diversity));
    distinct.push_back(row.distinct == 0 ? nlohmann::json() : nlohmann::json(row.distinct));
    nlohmann::json islands = nlohmann::json::array();
    for (const double best_of_island : row.island_best) islands.push_back(number_or_null(best_of_island));
    island_best.push_back(std::move(islands));
    migration.push_back(row.migration);
    for (std::size_t k = 0; k < stop_reasons_.size(); ++k) {
      stops[stop_reasons_[k]].push_back(k < row.stops.size() ? row.stops[k] : 0);
    }
  }
  return {{"from", from},         {"generation", generation}, {"best", best},           {"mean", mean},
          {"median", median},     {"worst", worst},           {"evaluations", evaluations}, {"stops", stops},
          {"diversity", diversity}, {"distinct", distinct},   {"island_best", island_best},
          {"migration", migration}, {"length", history_.size()}};
}

struct DashboardServer::Impl {
  MasterWatch* watch;  // null: no live master, only config.runs
  DashboardConfig config;
  httplib::Server http;
  std::mutex replay_mutex;
  std::map<std::string, std::string> replays;  // "RUN generation N", "RUN cell N", "RUN best" -> payload (a few, most recent)

  static std::string file_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return in ? text.str() : "";
  }

  // The genome file of generation `g`: from the run folder RUN when given, else from the master.
  std::string genome_text(const std::filesystem::path& run, std::size_t g) {
    if (!run.empty()) return file_text(run_file(run_file(run, "generations"), fmt::format("{:04d}.json", g)));
    if (watch == nullptr) throw std::runtime_error("no master to ask");
    const auto reply = watch->ask({.include_generation_best = true, .generation_best = static_cast<std::uint32_t>(g)});
    if (!reply) throw std::runtime_error("master unreachable");
    return reply->generation_best_json;
  }

  // The body a genome was evolved on, when not the paper's biped: the run folder's config.json holds
  // it (the master's status socket sends genomes, not bodies).
  static BodyPlan body_of(const std::filesystem::path& run, const BodyReference& reference) {
    if (run.empty()) {
      throw std::invalid_argument("it was evolved on the body '" + reference.name +
                                  "': start the dashboard with --run DIR (its config.json holds the body)");
    }
    const nlohmann::json recorded = read_json_file(run_file(run, "config.json"));
    if (!recorded.contains("body")) throw std::invalid_argument("the run's config.json records no body");
    BodyPlan body = recorded_body(recorded["body"], (run / "config.json").string());
    if (body_reference(&body) != reference) {
      throw std::invalid_argument("it was evolved on the body '" + reference.name + "', not the run's '" + body.name + "'");
    }
    return body;
  }

  // A generation's best, a MAP-Elites cell's elite (from the run folder), or (?best) the run's
  // best.json, of the run folder RUN (empty: the live master's run, with --run's folder if given).
  void replay(const httplib::Request& request, httplib::Response& response, const std::filesystem::path& run) {
    const bool of_best = request.has_param("best"), of_cell = request.has_param("cell");
    const auto number = of_best ? std::optional<std::size_t>(0) : size_parameter(request, of_cell ? "cell" : "generation");
    if (!number) return send_error(response, 400, "give ?generation=N (a generation number) or ?cell=N (an archive's cell)");
    const std::string what = of_best ? "the best" : fmt::format("{} {}", of_cell ? "cell" : "generation", *number);
    const std::string key = run.string() + " " + what;
    {
      const std::lock_guard lock(replay_mutex);
      if (auto it = replays.find(key); it != replays.end()) {
        return response.set_content(it->second, "application/octet-stream");
      }
    }
    std::string text;
    try {
      if (of_best) {
        if (run.empty()) return send_error(response, 404, "the best is read from a run's folder: browse it with --runs DIR");
        text = file_text(run_file(run, "best.json"));
        if (text.empty()) return send_error(response, 404, "the run has no best.json yet (it has not finished)");
      } else if (of_cell) {
        if (run.empty()) return send_error(response, 404, "a cell's elite is read from the run's folder: start the dashboard with --run DIR");
        text = file_text(run_file(run_file(run, "elites"), fmt::format("{:06d}.json", *number)));
        if (text.empty()) return send_error(response, 404, what + " holds no elite");
      } else {
        try {
          text = genome_text(run, *number);
        } catch (const std::invalid_argument&) {
          throw;
        } catch (const std::exception& error) {
          return send_error(response, 503, error.what());
        }
        if (text.empty()) return send_error(response, 404, what + " is not done (or not kept)");
      }
    } catch (const std::invalid_argument& refused) {
      return send_error(response, 403, refused.what());
    }
    std::string payload;
    try {
      const GenomeFile genome = genome_file_from_json(nlohmann::json::parse(text));
      EvaluationSettings settings{.controller = genome.controller,
                                  .steps = genome.evaluation_steps.value_or(EvaluationSettings{}.steps),
                                  .model = genome.settings.value_or(ModelConfig{})};
      if (genome.body) settings.body = std::make_shared<const BodyPlan>(body_of(run, *genome.body));
      payload = record_replay(genome, settings);
    } catch (const std::exception& error) {
      return send_error(response, 422, fmt::format("{}'s genome cannot be replayed: {}", what, error.what()));
    }
    {
      const std::lock_guard lock(replay_mutex);
      if (replays.size() >= 8) replays.erase(replays.begin());
      replays[key] = payload;
    }
    response.set_content(payload, "application/octet-stream");
  }

  // The run folder a request's ?path= names under --runs; an error answer (and nullopt) otherwise.
  std::optional<std::filesystem::path> requested_run(const httplib::Request& request, httplib::Response& response) {
    if (config.runs.empty()) {
      send_error(response, 404, "no runs folder: start the dashboard with --runs DIR");
      return std::nullopt;
    }
    try {
      return run_folder_under(config.runs, request.get_param_value("path"));
    } catch (const std::invalid_argument& refused) {
      const std::string why = refused.what();
      send_error(response, why.find("not a run folder") != std::string::npos || why.find("no run folder") != std::string::npos ? 404 : 403, why);
      return std::nullopt;
    }
  }

  // A MAP-Elites run's archive for the heat map, from the run folder: its grid, each elite
  // without its genes, and qd.csv's columns. 404 with "map_elites": false when there is none to
  // wait for (no --run, or not a MAP-Elites run), true while its first batch is being evaluated.
  void archive(httplib::Response& response) {
    auto missing = [&](const std::string& why, bool coming) {
      response.status = 404;
      response.set_content(nlohmann::json{{"error", why}, {"map_elites", coming}}.dump(), "application/json");
    };
    if (config.run.empty()) return missing("the archive is read from the run's folder: start the dashboard with --run DIR", false);
    try {
      if (!read_json_file(config.run / "config.json").contains("map_elites")) return missing("not a MAP-Elites run", false);
      if (!std::filesystem::exists(config.run / "archive.json")) return missing("no batch is done yet", true);
      nlohmann::json archive = read_json_file(config.run / "archive.json");
      for (nlohmann::json& elite : archive.at("elites")) elite.erase("genes");
      nlohmann::json qd = {{"batch", nlohmann::json::array()}, {"evaluations", nlohmann::json::array()},
                           {"coverage", nlohmann::json::array()}, {"qd_score", nlohmann::json::array()},
                           {"best", nlohmann::json::array()}};
      std::ifstream table(config.run / "qd.csv");
      std::string line;
      std::getline(table, line);  // the header: batch,evaluations,elites,coverage,qd_score,best,...
      while (std::getline(table, line)) {
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) v.push_back(std::stod(field));
        if (v.size() < 6) continue;  // a row being written
        qd["batch"].push_back(v[0]);
        qd["evaluations"].push_back(v[1]);
        qd["coverage"].push_back(v[3]);
        qd["qd_score"].push_back(v[4]);
        qd["best"].push_back(v[5]);
      }
      archive["qd"] = std::move(qd);
      response.set_content(archive.dump(), "application/json");
    } catch (const std::exception& error) {
      send_error(response, 500, std::string("cannot read the archive: ") + error.what());
    }
  }

  void routes() {
    http.set_payload_max_length(4096);
    http.set_read_timeout(5, 0);
    http.set_write_timeout(10, 0);
    http.set_keep_alive_max_count(1000);
    http.new_task_queue = [] { return new httplib::ThreadPool(4); };
    http.set_default_headers({{"Content-Security-Policy", "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:"},
                              {"X-Content-Type-Options", "nosniff"},
                              {"Cache-Control", "no-store"}});
    http.Get("/", [this](const httplib::Request&, httplib::Response& r) {
      if (watch != nullptr) return r.set_content(page("bipedevo dashboard", "live"), "text/html");
      r.set_content(page("bipedevo runs", "runs"), "text/html");
    });
    http.Get("/runs", [](const httplib::Request&, httplib::Response& r) { r.set_content(page("bipedevo runs", "runs"), "text/html"); });
    http.Get("/replay", [](const httplib::Request&, httplib::Response& r) { r.set_content(page("bipedevo replay", "replay"), "text/html"); });
    http.Get("/dashboard.js", [](const httplib::Request&, httplib::Response& r) {
      r.set_content(dashboard_assets::kDashboardScript, "text/javascript");
    });
    http.Get("/api/status", [this](const httplib::Request&, httplib::Response& r) {
      if (watch == nullptr) {
        return r.set_content(nlohmann::json{{"reachable", false}, {"error", "no master: browsing --runs"}, {"history_length", 0}}.dump(),
                             "application/json");
      }
      r.set_content(watch->status().dump(), "application/json");
    });
    http.Get("/api/history", [this](const httplib::Request& request, httplib::Response& r) {
      if (watch == nullptr) return send_error(r, 404, "no master: browsing --runs");
      const auto from = request.has_param("from") ? size_parameter(request, "from") : std::optional<std::size_t>(0);
      if (!from) return send_error(r, 400, "?from= must be a generation number");
      r.set_content(watch->history(*from, 2000).dump(), "application/json");
    });
    http.Get("/api/replay", [this](const httplib::Request& request, httplib::Response& r) { replay(request, r, config.run); });
    // A folder of runs (--runs): the list, one run's files as the page draws them, its replays.
    http.Get("/api/runs", [this](const httplib::Request&, httplib::Response& r) {
      if (config.runs.empty()) return send_error(r, 404, "no runs folder: start the dashboard with --runs DIR");
      try {
        r.set_content(nlohmann::json{{"root", config.runs.filename().string()}, {"runs", list_runs(config.runs)}}.dump(),
                      "application/json");
      } catch (const std::exception& error) {
        send_error(r, 500, error.what());
      }
    });
    http.Get("/api/run", [this](const httplib::Request& request, httplib::Response& r) {
      const auto run = requested_run(request, r);
      if (!run) return;
      try {
        r.set_content(run_view(config.runs, *run).dump(), "application/json");
      } catch (const std::invalid_argument& refused) {
        send_error(r, 403, refused.what());
      } catch (const std::exception& error) {
        send_error(r, 500, std::string("cannot read the run: ") + error.what());
      }
    });
    http.Get("/api/run/replay", [this](const httplib::Request& request, httplib::Response& r) {
      if (const auto run = requested_run(request, r)) replay(request, r, *run);
    });
    http.Get("/api/archive", [this](const httplib::Request&, httplib::Response& r) { archive(r); });
    // Read-only: nothing but GET (and HEAD) is served.
    const auto refuse = [](const httplib::Request&, httplib::Response& r) {
      send_error(r, 405, "the dashboard is read-only: only GET is served");
    };
    http.Post(".*", refuse);
    http.Put(".*", refuse);
    http.Patch(".*", refuse);
    http.Delete(".*", refuse);
    http.set_error_handler([](const httplib::Request& request, httplib::Response& r) {
      if (r.status == 404 && r.body.empty()) send_error(r, 404, "no such page: " + request.path);
    });
  }
};

DashboardServer::DashboardServer(MasterWatch* watch, DashboardConfig config)
    : impl_(new Impl{.watch = watch, .config = std::move(config)}) {
  impl_->routes();
}

DashboardServer::~DashboardServer() = default;

int DashboardServer::bind() {
  if (impl_->config.port == 0) {
    const int port = impl_->http.bind_to_any_port(impl_->config.host);
    if (port <= 0) throw std::runtime_error("cannot bind the dashboard to " + impl_->config.host);
    return port;
  }
  if (!impl_->http.bind_to_port(impl_->config.host, impl_->config.port)) {
    throw std::runtime_error(fmt::format("cannot bind the dashboard to {}:{} (in use, or not an address of this host)",
                                         impl_->config.host, impl_->config.port));
  }
  return impl_->config.port;
}

void DashboardServer::serve() { impl_->http.listen_after_bind(); }

void DashboardServer::stop() { impl_->http.stop(); }

}  // namespace bipedevo
