#include "master/master_main.h"

#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <zmq.hpp>

#include "common/json_file.h"
#include "common/logging.h"
#include "master/evolution.h"
#include "master/local_evaluator.h"
#include "master/status_server.h"
#include "master/zmq_dispatcher.h"

namespace bipedevo {
namespace {

// Set by SIGINT/SIGTERM; the run stops at the next poll and leaves its last checkpoint.
std::atomic<bool> g_stop_requested{false};

void on_signal(int) { g_stop_requested = true; }

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = &on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGUSR1, &action, nullptr);  // Slurm's warning before the time limit
}

// --resume DIR without --config reads DIR/config.toml, the flags of the run being resumed.
std::vector<std::string> with_resume_config(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string resume;
  bool has_config = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--config" || args[i].starts_with("--config=")) has_config = true;
    if (args[i] == "--resume" && i + 1 < args.size()) resume = args[i + 1];
    if (args[i].starts_with("--resume=")) resume = args[i].substr(9);
  }
  if (!resume.empty() && !has_config && std::filesystem::exists(std::filesystem::path(resume) / "config.toml")) {
    args.push_back("--config");
    args.push_back((std::filesystem::path(resume) / "config.toml").string());
  }
  return args;
}

}  // namespace

int master_main(int argc, char** argv) {
  MasterConfig config;
  std::string resume_dir;
  CLI::App app{"bipedevo-master: evolves biped rhythm generators (Paul, \"Bilateral Decoupling\"), "
               "sending genomes to bipedevo-worker processes over ZeroMQ"};
  app.option_defaults()->always_capture_default();
  add_master_options(app, config, resume_dir);
  app.get_option("--resume")->configurable(false);
  try {
    std::vector<std::string> args = with_resume_config(argc, argv);
    std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
    app.parse(args);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }

  try {
    log::init("master", log::level_from_string(config.log_level));
    if (!resume_dir.empty()) {
      config.out = resume_dir;
      config.resume = true;
    }
    config.validate();
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-master: " << error.what() << "\n";
    return 2;
  }

  install_signal_handlers();
  try {
    ProgressBoard board;
    Evolution evolution(config, board);
    write_file_atomically(config.out / "config.toml", app.config_to_str(true, false));

    zmq::context_t context;
    std::unique_ptr<Evaluator> evaluator;
    std::unique_ptr<StatusServer> status;
    if (config.local_threads > 0) {
      evaluator = std::make_unique<LocalEvaluator>(config.evaluation, config.local_threads);
    } else {
      auto dispatcher = std::make_unique<ZmqDispatcher>(
          context,
          DispatcherConfig{.bind = config.bind, .run_id = run_id(config),
                           .heartbeat_interval_ms = config.heartbeat_interval_ms,
                           .heartbeat_timeout_ms = config.heartbeat_timeout_ms},
          config.evaluation, g_stop_requested);
      if (!config.status_bind.empty()) {
        status = std::make_unique<StatusServer>(context, config.status_bind, board, *dispatcher);
        dispatcher->add_participant(*status);
      }
      evaluator = std::move(dispatcher);
    }
    evolution.run(*evaluator);
    const auto& stats = evolution.state().stats.back();
    log::get()->info("run finished: best fitness {:.3f} after {} generations; results in {}", stats.best,
                     evolution.state().generations_done, config.out.string());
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
