#include "master/master_main.h"

#include <csignal>
#include <iostream>
#include <memory>
#include <variant>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "common/cli/cli.h"
#include "common/net/curve.h"
#include "common/util/json_file.h"
#include "common/sim/ode_handle.h"
#include "common/util/logging.h"
#include "master/algorithm.h"
#include "master/evaluation_service.h"
#include "master/local_evaluator.h"
#include "master/master_config.h"
#include "master/metrics.h"
#include "master/status_server.h"
#include "master/zmq_dispatcher.h"

namespace bipedevo {
namespace {

// The folder given with --resume, if any (looked up before parsing: its config.json is the
// starting point that the other flags then override).
std::string resume_folder(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--resume" && i + 1 < argc) return argv[i + 1];
    if (arg.starts_with("--resume=")) return arg.substr(9);
  }
  return "";
}

// The configuration from --resume's config.json (if any), the --config file and the flags,
// validated; or the exit code when there is nothing to run (--help, a bad value).
std::variant<MasterConfig, int> parse_config(int argc, char** argv) {
  MasterConfig config;
  std::string resume_dir;
  if (const std::string folder = resume_folder(argc, argv); !folder.empty()) {
    try {
      config = master_config_from_json(read_json_file(std::filesystem::path(folder) / "config.json"));
    } catch (const std::exception& error) {
      std::cerr << "bipedevo-master: cannot resume " << folder << ": " << error.what() << "\n";
      return 2;
    }
  }
  CLI::App app{"bipedevo-master: evolves biped rhythm generators (Paul, \"Bilateral Decoupling\"), "
               "sending genomes to bipedevo-worker processes over ZeroMQ"};
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  const MasterOptions options = add_master_options(app, config, resume_dir);
  app.get_option("--resume")->configurable(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  complete_from_options(config, options);
  try {
    log::init("master", log::level_from_string(config.log_level));
    if (!resume_dir.empty()) {
      config.out = resume_dir;
      config.resume = true;
    }
    read_body(config);
    config.validate();
    read_initial_population(config);
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-master: " << error.what() << "\n";
    return 2;
  }
  return config;
}

// The sockets and the evaluator of a run: in-process threads or the ZeroMQ dispatcher (with
// CURVE's authenticator, up before the sockets bind), and the status server on its own thread.
struct Service {
  zmq::context_t context;
  std::unique_ptr<CurveAuthenticator> authenticator;
  ZmqDispatcher* dispatcher = nullptr;
  std::unique_ptr<Evaluator> evaluator;
  std::unique_ptr<StatusServer> status;  // after the evaluator: stops before it goes
  std::unique_ptr<MetricsServer> metrics;
  std::unique_ptr<EvaluationService> evaluation;  // --serve

  Service(const MasterConfig& config, ProgressBoard& board, const std::atomic<bool>& stop_requested) {
    std::string curve_secret;
    if (!config.curve_secret_key.empty()) {
      curve_secret = read_curve_key(config.curve_secret_key);
      const auto clients = read_curve_public_keys(config.curve_clients);
      authenticator = std::make_unique<CurveAuthenticator>(context, clients);
      log::get()->info("CURVE required on the worker, status and client sockets; {} client keys admitted",
                       clients.size());
    }
    if (config.local_threads > 0) {
      evaluator = std::make_unique<LocalEvaluator>(config.local_threads, &stop_requested);
    } else {
      auto zmq_dispatcher = std::make_unique<ZmqDispatcher>(
          context,
          DispatcherConfig{.bind = config.bind, .run_id = run_id(config),
                           .heartbeat_interval_ms = config.heartbeat_interval_ms,
                           .heartbeat_timeout_ms = config.heartbeat_timeout_ms,
                           .curve_secret_key = curve_secret,
                           .verify_fraction = config.verify_fraction,
                           .verify_salt = config.ga.seed,
                           .allow_null_workers = config.allow_null_workers},
          stop_requested);
      dispatcher = zmq_dispatcher.get();
      evaluator = std::move(zmq_dispatcher);
    }
    if (config.serve) {
      evaluation = std::make_unique<EvaluationService>(
          context,
          ServiceConfig{.bind = config.client_bind, .heartbeat_timeout_ms = config.heartbeat_timeout_ms,
                        .curve_secret_key = curve_secret, .cache = config.fitness_cache},
          *dispatcher, stop_requested);
    }
    if (!config.status_bind.empty()) {
      status = std::make_unique<StatusServer>(context, config.status_bind, board, *evaluator, curve_secret);
    }
    if (!config.metrics_bind.empty()) {
      metrics = std::make_unique<MetricsServer>(config.metrics_bind, board, *evaluator,
                                                status ? &status->refused() : nullptr);
    }
  }
};

}  // namespace

int master_main(int argc, char** argv) {
  auto parsed = parse_config(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const MasterConfig& config = std::get<MasterConfig>(parsed);
  // The run stops at the next poll and leaves its last checkpoint; SIGUSR1 is Slurm's warning
  // before a time limit.
  const std::atomic<bool>& stop_requested = stop_on_signals({SIGINT, SIGTERM, SIGUSR1});
  try {
    ProgressBoard board;
    if (config.serve) {
      {
        const std::lock_guard lock(board.mutex);
        board.state = RunPhase::kServing;
      }
      Service service(config, board, stop_requested);
      service.evaluation->run();
      service.dispatcher->log_incidents();
      log_ode_message_count();
      return 0;
    }
    const std::unique_ptr<Run> run = algorithm_kind(config.algorithm).make(config, board);
    Service service(config, board, stop_requested);
    if (service.dispatcher != nullptr && config.min_workers > 0) {
      {
        const std::lock_guard lock(board.mutex);
        board.state = RunPhase::kWaitingForWorkers;
      }
      service.dispatcher->wait_for_workers(static_cast<std::size_t>(config.min_workers));
    }
    run->run(*service.evaluator);
    if (service.dispatcher != nullptr) service.dispatcher->log_incidents();
    log_ode_message_count();
    log::get()->info("{}", run->summary());
    return 0;
  } catch (const Interrupted&) {
    log::get()->warn("stopped by signal; the checkpoint holds every completed generation. Resume with: "
                     "bipedevo-master --resume {}",
                     config.out.string());
    return 130;
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-master: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace bipedevo
