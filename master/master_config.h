// bipedevo-master's one configuration: the GA, the evaluation, the service. Parsed and
// validated in main (flags override the --config file), passed down by const&.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include "common/net/wire_codec.h"
#include "master/evaluator.h"
#include "master/ga.h"
#include "master/island_config.h"
#include "master/search_settings.h"

namespace bipedevo {

struct MasterConfig {
  // What searches: a name registered in master/algorithms.cpp; "ga", the paper's, by default.
  std::string algorithm = "ga";
  GaConfig ga;  // its seed seeds every search
  IslandConfig islands;  // count 1: the paper's one population
  // Every other search's own settings, declared by it (AlgorithmKind::settings); the chosen
  // one's are read by `searches.of<Its>(algorithm)`.
  SearchSettingsSet searches;
  // Set on the configuration of an island of a run of islands with migration: which one (its
  // results depend on the others', so it cannot be resumed alone). Empty otherwise.
  std::string island_of;
  EvaluationSettings evaluation;
  std::string bind = "tcp://127.0.0.1:5555";         // workers connect here
  std::string status_bind = "tcp://127.0.0.1:5556";  // progress requests; "" for none
  std::string metrics_bind;                            // Prometheus /metrics (HOST:PORT); "" for none
  // The evaluation service: no GA; clients send batches of genomes to client_bind.
  bool serve = false;
  std::string client_bind = "tcp://127.0.0.1:5557";
  std::filesystem::path out = "bipedevo-run";
  bool resume = false;
  // The GA's checkpoint after every generation (0), or at most every this many seconds (and
  // after the run's last generation): what a crash can cost is the evaluations since.
  double checkpoint_interval_s = 0;
  // Generation 0 from another run's evaluated population (its checkpoint, or its folder), best
  // first, re-evaluated under this run's settings, the rest random; empty: random (the paper).
  // initial_genes holds its genomes once read (read_initial_population), and the results
  // fingerprint names them, so a resume refuses a changed file.
  std::filesystem::path initial_population;
  std::vector<std::vector<double>> initial_genes;
  // --body: the robot as a URDF file instead of the paper's biped (read into evaluation.body by
  // read_body); config.json keeps its text, so a resume needs no file and refuses another body.
  std::filesystem::path body_file;
  std::vector<std::string> body_feet;  // --feet: the body's foot links, when its tree does not make them plain
  std::string body_units = "si";       // --body-units: the file's units of length and mass (urdf_body.h)
  int heartbeat_interval_ms = wire::kHeartbeatIntervalMs;
  int heartbeat_timeout_ms = wire::kHeartbeatTimeoutMs;  // a worker silent this long is gone; its work is re-sent
  int local_threads = 0;            // > 0: evaluate in this process, no workers
  // CURVE on the worker and status sockets: the master's secret key file and a folder of the
  // public keys (*.pub) of the clients it admits. Both empty: no CURVE.
  std::string curve_secret_key;
  std::string curve_clients;
  // Share of results re-evaluated on a second worker (disagreements refereed by the master).
  double verify_fraction = 0;
  // Answer exact copies of genomes scored earlier in the run from a cache (same results).
  bool fitness_cache = true;
  // Wait for this many workers before the first generation (benchmarks, clusters).
  int min_workers = 0;
  // Admit bipedevo-worker --null-evaluation (benchmarks only: fitness is not computed).
  bool allow_null_workers = false;
  std::string log_level = "info";

  // Throws std::invalid_argument naming the bad value (each algorithm's own settings checked by
  // its AlgorithmKind).
  void validate() const;
};

// Where a field of MasterConfig lives in config.json: at the top (and in the results
// fingerprint), in "ga" (likewise), in "islands" (likewise, and only for more than one island),
// in "service", or nowhere (this session only). A search's own settings and its name go to its
// section (AlgorithmKind::section; likewise, and only with that --algorithm); the GA, the
// default, records none.
enum class FieldSection { kResults, kGa, kIslands, kService, kSession };

// The flags add_master_options made, by field name, to tell which were given.
struct MasterOptions {
  std::map<std::string, CLI::Option*> by_field;
  [[nodiscard]] bool given(const std::string& field) const;
};

// Adds every flag (the model's included); `resume_dir` receives --resume DIR.
MasterOptions add_master_options(CLI::App& app, MasterConfig& config, std::string& resume_dir);
// After parsing: the GA's survivors, crossover pairs and mutated copies follow a given
// --population in the paper's proportions, unless given themselves.
void complete_from_options(MasterConfig& config, const MasterOptions& options);

// The effective configuration as written to config.json, and back (for --resume DIR, which
// starts from DIR/config.json; flags given then override it). from_json throws
// std::invalid_argument naming a missing or mistyped field.
nlohmann::json to_json(const MasterConfig& config);
MasterConfig master_config_from_json(const nlohmann::json& j);

// Digest of what shapes a run's results (GA except the generation count, controller, steps,
// model): resuming under another configuration is refused.
[[nodiscard]] std::string results_fingerprint(const MasterConfig& config);

[[nodiscard]] std::string run_id(const MasterConfig& config);

// Reads config.initial_population's genomes into config.initial_genes and makes its path absolute,
// as config.json records it (nothing when empty).
// Throws std::invalid_argument naming the file and the problem.
void read_initial_population(MasterConfig& config);
// Reads config.body_file (if given) into config.evaluation.body. Throws std::invalid_argument.
void read_body(MasterConfig& config);

}  // namespace bipedevo
