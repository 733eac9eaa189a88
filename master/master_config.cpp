#include "master/master_config.h"

#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/util/digest.h"
#include "common/cli/model_options.h"

namespace bipedevo {

void MasterConfig::validate() const {
  evaluation.model.validate();
  ga.validate(layout_for(evaluation.controller).genes());
  if (evaluation.steps < 1 || evaluation.steps > kMaxSteps) {
    throw std::invalid_argument("steps must be in [1, " + std::to_string(kMaxSteps) + "], got " +
                                std::to_string(evaluation.steps));
  }
  if (bind.empty()) throw std::invalid_argument("--bind must name an endpoint, e.g. tcp://127.0.0.1:5555");
  if (heartbeat_interval_ms < 10 || heartbeat_interval_ms > 60'000) {
    throw std::invalid_argument("heartbeat interval must be in [10, 60000] ms, got " +
                                std::to_string(heartbeat_interval_ms));
  }
  if (heartbeat_timeout_ms < 2 * heartbeat_interval_ms) {
    throw std::invalid_argument("heartbeat timeout (" + std::to_string(heartbeat_timeout_ms) +
                                " ms) must be at least twice the interval (" + std::to_string(heartbeat_interval_ms) +
                                " ms)");
  }
  if (local_threads < 0 || local_threads > 1024) {
    throw std::invalid_argument("local threads must be in [0, 1024], got " + std::to_string(local_threads));
  }
  if (out.empty()) throw std::invalid_argument("--out must name a folder");
  if (!(verify_fraction >= 0 && verify_fraction <= 1)) {
    throw std::invalid_argument("--verify-fraction must be in [0, 1], got " + std::to_string(verify_fraction));
  }
  if (min_workers < 0 || min_workers > 100000) {
    throw std::invalid_argument("--min-workers must be in [0, 100000], got " + std::to_string(min_workers));
  }
  if (min_workers > 0 && local_threads > 0) throw std::invalid_argument("--min-workers needs workers, not --local-threads");
  if (curve_secret_key.empty() != curve_clients.empty()) {
    throw std::invalid_argument("CURVE needs both --curve-secret-key FILE and --curve-clients DIR");
  }
}

void add_master_options(CLI::App& app, MasterConfig& c, std::string& resume_dir) {
  app.set_config("--config", "", "TOML/INI file setting any flag (key = flag name without dashes); flags override it");
  add_parsed_option(app, "--controller", c.evaluation.controller, controller_from_string,
                    "decoupled (Sec. 3.1), global (Sec. 3.2), contralateral (+ links between the legs' "
                    "networks) or monolithic (one network, Paul & Bongard 2001); default decoupled")
      ->group("Run");
  app.add_option("--population", c.ga.population, "population size (default 200)")->group("GA");
  app.add_option("--generations", c.ga.generations, "generations, including the random first (default 300)")->group("GA");
  app.add_option("--survivors", c.ga.survivors, "genomes kept each generation (default 100)")->group("GA");
  app.add_option("--tournament-size", c.ga.tournament_size, "tournament size (default 3)")->group("GA");
  app.add_option("--crossover-pairs", c.ga.crossover_pairs, "one-point crossings, two children each (default 25)")->group("GA");
  app.add_option("--mutated-copies", c.ga.mutated_copies, "mutated copies per generation (default 50)")->group("GA");
  app.add_option("--mutations-per-genome", c.ga.mutations_per_genome, "mean gene replacements per new genome (default 7)")
      ->group("GA");
  app.add_option("--mutate-crossover-children", c.ga.mutate_crossover_children,
                 "also mutate crossover children (default true)")
      ->group("GA");
  add_parsed_option(app, "--copy-source", c.ga.copy_source, copy_source_from_string,
                    "mutated copies drawn from survivors or population (default survivors)")
      ->group("GA");
  app.add_option("--seed", c.ga.seed, "random seed: the run is a function of seed and configuration (default 1)")->group("GA");
  app.add_option("--steps", c.evaluation.steps, "simulation steps per evaluation (default 2000)")->group("Run");
  app.add_option("--out", c.out, "output folder (default bipedevo-run)")->group("Run");
  app.add_option("--resume", resume_dir, "continue the run in this folder from its last checkpoint")->group("Run");
  app.add_option("--bind", c.bind, "endpoint workers connect to (default tcp://127.0.0.1:5555)")->group("Service");
  app.add_option("--status-bind", c.status_bind, "endpoint answering progress requests, \"\" for none (default tcp://127.0.0.1:5556)")
      ->group("Service");
  app.add_option("--heartbeat-interval-ms", c.heartbeat_interval_ms, "heartbeat period (default 1000)")->group("Service");
  app.add_option("--heartbeat-timeout-ms", c.heartbeat_timeout_ms,
                 "a worker silent this long is dropped and its work re-sent (default 5000)")
      ->group("Service");
  app.add_option("--local-threads", c.local_threads, "evaluate in-process on N threads instead of workers (default 0)")
      ->group("Service");
  app.add_option("--log-level", c.log_level, "trace, debug, info, warn, error (default info)")->group("Service");
  app.add_option("--curve-secret-key", c.curve_secret_key,
                 "require CURVE on the worker and status sockets: the master's secret key (bipedevo-keygen)")
      ->group("Service");
  app.add_option("--curve-clients", c.curve_clients, "with --curve-secret-key: folder of admitted clients' *.pub keys")
      ->group("Service");
  app.add_option("--verify-fraction", c.verify_fraction,
                 "share of results re-evaluated on a second worker; a worker proven wrong is excluded (default 0)")
      ->group("Service");
  app.add_option("--fitness-cache", c.fitness_cache,
                 "answer exact copies of genomes scored earlier from a cache; results are the same (default true)")
      ->group("Run");
  app.add_option("--min-workers", c.min_workers, "wait for this many workers before the first generation (default 0)")
      ->group("Service");
  app.add_flag("--allow-null-workers", c.allow_null_workers,
               "BENCHMARKS ONLY: admit bipedevo-worker --null-evaluation, whose results are not fitnesses")
      ->group("Service");
  add_model_options(app, c.evaluation.model);
}

namespace {

// Everything that shapes a run's results.
nlohmann::json results_json(const MasterConfig& c) {
  return {{"controller", to_string(c.evaluation.controller)},
          {"steps", c.evaluation.steps},
          {"ga",
           {{"population", c.ga.population},
            {"generations", c.ga.generations},
            {"survivors", c.ga.survivors},
            {"tournament_size", c.ga.tournament_size},
            {"crossover_pairs", c.ga.crossover_pairs},
            {"mutated_copies", c.ga.mutated_copies},
            {"mutations_per_genome", c.ga.mutations_per_genome},
            {"mutate_crossover_children", c.ga.mutate_crossover_children},
            {"copy_source", to_string(c.ga.copy_source)},
            {"seed", c.ga.seed}}},
          {"model", c.evaluation.model},
          {"fitness_cache", c.fitness_cache},
          {"settings_fingerprint", settings_fingerprint(c.evaluation.model)}};
}

}  // namespace

nlohmann::json to_json(const MasterConfig& c) {
  nlohmann::json j = results_json(c);
  j["run_id"] = run_id(c);
  j["results_fingerprint"] = results_fingerprint(c);
  j["service"] = {{"bind", c.bind},
                  {"status_bind", c.status_bind},
                  {"heartbeat_interval_ms", c.heartbeat_interval_ms},
                  {"heartbeat_timeout_ms", c.heartbeat_timeout_ms},
                  {"local_threads", c.local_threads},
                  {"curve_secret_key", c.curve_secret_key},
                  {"curve_clients", c.curve_clients},
                  {"verify_fraction", c.verify_fraction},
                  {"min_workers", c.min_workers},
                  {"allow_null_workers", c.allow_null_workers}};
  return j;
}

MasterConfig master_config_from_json(const nlohmann::json& j) {
  try {
    MasterConfig c;
    c.evaluation.controller = controller_from_string(j.at("controller").get<std::string>());
    c.evaluation.steps = j.at("steps").get<int>();
    const auto& ga = j.at("ga");
    c.ga.population = ga.at("population").get<int>();
    c.ga.generations = ga.at("generations").get<int>();
    c.ga.survivors = ga.at("survivors").get<int>();
    c.ga.tournament_size = ga.at("tournament_size").get<int>();
    c.ga.crossover_pairs = ga.at("crossover_pairs").get<int>();
    c.ga.mutated_copies = ga.at("mutated_copies").get<int>();
    c.ga.mutations_per_genome = ga.at("mutations_per_genome").get<double>();
    c.ga.mutate_crossover_children = ga.at("mutate_crossover_children").get<bool>();
    c.ga.copy_source = copy_source_from_string(ga.at("copy_source").get<std::string>());
    c.ga.seed = ga.at("seed").get<std::uint64_t>();
    c.evaluation.model = j.at("model").get<ModelConfig>();
    c.fitness_cache = j.at("fitness_cache").get<bool>();
    const auto& service = j.at("service");
    c.bind = service.at("bind").get<std::string>();
    c.status_bind = service.at("status_bind").get<std::string>();
    c.heartbeat_interval_ms = service.at("heartbeat_interval_ms").get<int>();
    c.heartbeat_timeout_ms = service.at("heartbeat_timeout_ms").get<int>();
    c.local_threads = service.at("local_threads").get<int>();
    c.curve_secret_key = service.value("curve_secret_key", "");
    c.curve_clients = service.value("curve_clients", "");
    c.verify_fraction = service.value("verify_fraction", 0.0);
    c.min_workers = service.value("min_workers", 0);
    c.allow_null_workers = service.value("allow_null_workers", false);
    return c;
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("config.json: ") + error.what());
  }
}

std::string results_fingerprint(const MasterConfig& config) {
  nlohmann::json j = results_json(config);
  j["ga"].erase("generations");  // a run may be resumed with more generations
  j.erase("model");                // named by settings_fingerprint, which ignores defaulted additions
  return digest_hex(j.dump());
}

std::string run_id(const MasterConfig& config) {
  return to_string(config.evaluation.controller) + "-seed" + std::to_string(config.ga.seed);
}

}  // namespace bipedevo
