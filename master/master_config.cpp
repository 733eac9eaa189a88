#include "master/master_config.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/cli/model_options.h"
#include "common/sim/urdf_body.h"
#include "common/util/digest.h"
#include "common/util/fields.h"
#include "master/algorithm.h"
#include "master/run_state.h"

namespace bipedevo {
namespace {

// MasterConfig's one field list (the model's is visit_model_fields; a search's own, its
// SettingsOf): calls visit(name, section, group, field, help, range) for each field of `c`
// (const or not).
template <typename Config, typename Visitor>
void visit_master_fields(Config& c, Visitor&& visit) {
  using S = FieldSection;
  visit("controller", S::kResults, "Run", c.evaluation.controller,
        "a registered controller kind (bipedevo-worker --controllers): decoupled (Sec. 3.1), global (Sec. 3.2), "
        "contralateral (+ links between the legs' networks), monolithic (one network, Paul & Bongard 2001), "
        "matsuoka (an oscillator per joint)",
        Unbounded{});
  visit("steps", S::kResults, "Run", c.evaluation.steps, "simulation steps per evaluation", Range{1, kMaxSteps});
  visit("out", S::kSession, "Run", c.out, "output folder", Unbounded{});
  visit("checkpoint_interval_s", S::kService, "Run", c.checkpoint_interval_s,
        "the GA's checkpoint at most every this many seconds (and after the last generation) instead of after every "
        "generation (0); a crash costs the evaluations since, which a resume re-computes to the same bytes",
        Range{0.0, 1e6});
  visit("fitness_cache", S::kResults, "Run", c.fitness_cache,
        "answer exact copies of genomes scored earlier from a cache; results are the same", Unbounded{});
  visit("population", S::kGa, "GA", c.ga.population,
        "population size; survivors, crossover pairs and mutated copies follow it (1/2, 1/8, 1/4) unless given",
        Range{2, 1'000'000});
  visit("generations", S::kGa, "GA", c.ga.generations, "generations, including the random first", Range{1, 1'000'000});
  visit("survivors", S::kGa, "GA", c.ga.survivors, "genomes kept each generation", Range{1, 999'999});
  visit("tournament_size", S::kGa, "GA", c.ga.tournament_size, "tournament size", Range{1, 999'999});
  visit("crossover_pairs", S::kGa, "GA", c.ga.crossover_pairs, "one-point crossings, two children each",
        Range{0, 500'000});
  visit("mutated_copies", S::kGa, "GA", c.ga.mutated_copies, "mutated copies per generation", Range{0, 1'000'000});
  visit("mutations_per_genome", S::kGa, "GA", c.ga.mutations_per_genome, "mean gene replacements per new genome",
        Range{0.0, 1024.0});
  visit("mutate_crossover_children", S::kGa, "GA", c.ga.mutate_crossover_children, "also mutate crossover children",
        Unbounded{});
  visit("copy_source", S::kGa, "GA", c.ga.copy_source, "mutated copies drawn from survivors or population",
        Unbounded{});
  visit("seed", S::kGa, "GA", c.ga.seed, "random seed: the run is a function of seed and configuration", Unbounded{});
  visit("islands", S::kIslands, "Islands", c.islands.count,
        "beyond the paper: N runs of the search, island k on seed + k, exchanging migrants", Range{1, 1000});
  visit("migration_interval", S::kIslands, "Islands", c.islands.migration_interval,
        "with --islands: generations (batches) between migrations; 0: none, each island the single run of its seed",
        Range{0, 1'000'000});
  visit("migrants", S::kIslands, "Islands", c.islands.migrants,
        "with --islands: the best N of an island go to the island it sends to (the GA's replace its worst N; "
        "MAP-Elites' elites go into their cells; CMA-ES' samples are injected into its next generation)",
        Range{0, 500'000});
  visit("topology", S::kIslands, "Islands", c.islands.topology,
        "with --islands: ring (island k sends to k + 1) or random (a ring in an order drawn at each migration)",
        Unbounded{});
  visit("bind", S::kService, "Service", c.bind, "endpoint workers connect to", Unbounded{});
  visit("status_bind", S::kService, "Service", c.status_bind, "endpoint answering progress requests, \"\" for none",
        Unbounded{});
  visit("heartbeat_interval_ms", S::kService, "Service", c.heartbeat_interval_ms, "heartbeat period",
        Range{10, 60'000});
  visit("heartbeat_timeout_ms", S::kService, "Service", c.heartbeat_timeout_ms,
        "a worker silent this long is dropped and its work re-sent", Range{20, 600'000});
  visit("local_threads", S::kService, "Service", c.local_threads,
        "evaluate in-process on N threads instead of workers", Range{0, 1024});
  visit("metrics_bind", S::kSession, "Service", c.metrics_bind,
        "serve Prometheus /metrics on HOST:PORT (e.g. 127.0.0.1:9464), \"\" for none", Unbounded{});
  visit("serve", S::kSession, "Service", c.serve,
        "run no GA: serve evaluation requests from clients (python/bipedevo/client.py) on --client-bind", Switch{});
  visit("client_bind", S::kSession, "Service", c.client_bind, "with --serve: endpoint clients connect to",
        Unbounded{});
  visit("log_level", S::kSession, "Service", c.log_level, "trace, debug, info, warn, error", Unbounded{});
  visit("curve_secret_key", S::kService, "Service", c.curve_secret_key,
        "require CURVE on the worker and status sockets: the master's secret key (bipedevo-keygen)", Unbounded{});
  visit("curve_clients", S::kService, "Service", c.curve_clients,
        "with --curve-secret-key: folder of admitted clients' *.pub keys", Unbounded{});
  visit("verify_fraction", S::kService, "Service", c.verify_fraction,
        "share of results re-evaluated on a second worker; a worker proven wrong is excluded", Range{0.0, 1.0});
  visit("min_workers", S::kService, "Service", c.min_workers, "wait for this many workers before the first generation",
        Range{0, 100'000});
  visit("allow_null_workers", S::kService, "Service", c.allow_null_workers,
        "BENCHMARKS ONLY: admit bipedevo-worker --null-evaluation, whose results are not fitnesses", Switch{});
}

// The JSON object a section's fields go to (nullptr: not recorded).
nlohmann::json* section_of(nlohmann::json& j, FieldSection section) {
  switch (section) {
    case FieldSection::kResults: return &j;
    case FieldSection::kGa: return &j["ga"];
    case FieldSection::kIslands: return &j["islands"];
    case FieldSection::kService: return &j["service"];
    case FieldSection::kSession: return nullptr;
  }
  return nullptr;
}

// Everything that shapes a run's results.
nlohmann::json results_json(const MasterConfig& c) {
  nlohmann::json j;
  visit_master_fields(c, [&](const char* name, FieldSection section, const char*, const auto& field, const char*,
                             const auto&) {
    if (section == FieldSection::kResults || section == FieldSection::kGa ||
        (section == FieldSection::kIslands && c.islands.count > 1)) {
      (*section_of(j, section))[name] = field_to_json(field);
    }
  });
  if (const AlgorithmKind* kind = find_algorithm_kind(c.algorithm); kind != nullptr && !kind->section.empty()) {
    nlohmann::json& own = j[kind->section];
    if (const SearchSettings* settings = c.searches.find(kind->name)) own = settings->to_json();
    own["algorithm"] = kind->name;
  }
  if (!c.island_of.empty()) j["island_of"] = c.island_of;
  j["model"] = c.evaluation.model;
  j["settings_fingerprint"] = settings_fingerprint(c.evaluation.model);
  // Only when given: a run on the paper's biped, or from random genomes, records nothing of them.
  if (c.evaluation.body) {
    j["body"] = {{"name", c.evaluation.body->name},
                 {"digest", body_digest(*c.evaluation.body)},
                 {"urdf", to_urdf(*c.evaluation.body)}};
  }
  if (!c.initial_population.empty()) {
    j["initial_population"] = {{"from", c.initial_population.string()},
                               {"genomes", c.initial_genes.size()},
                               {"digest", digest_hex(nlohmann::json(c.initial_genes).dump())}};
  }
  return j;
}

}  // namespace

namespace {

// --serve's own refusals: it runs no search, so what only a run can use is refused.
void check_service(const MasterConfig& c) {
  if (c.local_threads > 0) throw std::invalid_argument("--serve needs workers, not --local-threads");
  if (c.client_bind.empty()) throw std::invalid_argument("--serve needs --client-bind ENDPOINT");
  if (c.resume) throw std::invalid_argument("--serve runs no GA: there is nothing to --resume");
  if (!c.body_file.empty()) {
    throw std::invalid_argument("--serve runs no GA: its clients name their own settings (--body is for a run)");
  }
  if (!c.initial_population.empty()) {
    throw std::invalid_argument("--serve runs no GA: it has no generation 0 for --initial-population");
  }
  if (c.islands.count > 1) {
    throw std::invalid_argument("--serve runs no GA: it has no islands (--islands " + std::to_string(c.islands.count) +
                                ")");
  }
  if (c.algorithm != "ga") {
    throw std::invalid_argument("--serve runs no search: it cannot be used with --algorithm " + c.algorithm);
  }
}

// Islands' own refusals, whatever the search: migration that moves nothing, or of a search
// that has no migrants.
void check_islands(const MasterConfig& c, const AlgorithmKind& kind) {
  const IslandConfig& islands = c.islands;
  if (islands.count <= 1 || islands.migration_interval == 0) return;
  if (islands.migrants == 0) {
    throw std::invalid_argument("--migrants 0 with --migration-interval " + std::to_string(islands.migration_interval) +
                                " moves nothing; give --migration-interval 0 for independent islands");
  }
  if (!kind.migrates) {
    throw std::invalid_argument("--algorithm " + c.algorithm +
                                " has no migrants: give --migration-interval 0 for independent islands");
  }
}

// The model settings a run's master sets itself, each generation, refused when given.
void check_master_set_settings(const ModelConfig& model) {
  if (model.evaluation_noise_resample && !model.noisy_evaluation()) {
    throw std::invalid_argument("--evaluation-noise-resample needs noise to draw afresh: "
                                "--evaluation-noise-force, --evaluation-push-force or --evaluation-friction-spread");
  }
  if (model.resampled_evaluation() && model.evaluation_noise_round != 0) {
    throw std::invalid_argument("the model's evaluation_noise_round (" + std::to_string(model.evaluation_noise_round) +
                                ") cannot be set with --evaluation-noise-resample: the master sets it each generation");
  }
  if (model.evaluation_cutoff_threshold_ul != 0 || model.evaluation_cutoff_speed_ul_per_step != 0) {
    throw std::invalid_argument("the model's evaluation_cutoff_threshold_ul and evaluation_cutoff_speed_ul_per_step "
                                "are set by the master each generation (--evaluation-cutoff-factor)");
  }
}

void check_endpoints(const MasterConfig& c) {
  if (c.bind.empty()) throw std::invalid_argument("--bind must name an endpoint, e.g. tcp://127.0.0.1:5555");
  if (c.heartbeat_timeout_ms < 2 * c.heartbeat_interval_ms) {
    throw std::invalid_argument("heartbeat timeout (" + std::to_string(c.heartbeat_timeout_ms) +
                                " ms) must be at least twice the interval (" +
                                std::to_string(c.heartbeat_interval_ms) + " ms)");
  }
  if (!c.metrics_bind.empty()) {
    const auto colon = c.metrics_bind.rfind(':');
    const std::string port = colon == std::string::npos ? "" : c.metrics_bind.substr(colon + 1);
    if (colon == 0 || port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) {
      throw std::invalid_argument("--metrics-bind must be HOST:PORT (e.g. 127.0.0.1:9464), got '" + c.metrics_bind +
                                  "'");
    }
  }
  if (c.curve_secret_key.empty() != c.curve_clients.empty()) {
    throw std::invalid_argument("CURVE needs both --curve-secret-key FILE and --curve-clients DIR");
  }
}

}  // namespace

// Each part refuses what it owns: the ranges (the field lists), the model, the GA's proportions,
// the endpoints, the service, the islands, the chosen search (its kind's check).
void MasterConfig::validate() const {
  visit_master_fields(*this, [](const char* name, FieldSection, const char*, const auto& field, const char*,
                                const auto& range) { require_in("", flag_name(name).c_str(), field, range); });
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    if (const SearchSettings* settings = searches.find(kind.name)) settings->check_ranges();
  }
  evaluation.model.validate();
  ga.validate(genome_layout(evaluation).genes());
  check_endpoints(*this);
  if (out.empty()) throw std::invalid_argument("--out must name a folder");
  if (min_workers > 0 && local_threads > 0) throw std::invalid_argument("--min-workers needs workers, not --local-threads");
  if (!island_of.empty()) {
    throw std::invalid_argument("this folder is " + island_of +
                                ": its migrants come from the other islands, so it resumes only with them "
                                "(bipedevo-master --resume the run's folder, two levels up)");
  }
  const AlgorithmKind& kind = algorithm_kind(algorithm);  // names an unknown one
  if (serve) {
    check_service(*this);
    return;
  }
  check_islands(*this, kind);
  kind.check(*this);
  check_master_set_settings(evaluation.model);
}

bool MasterOptions::given(const std::string& field) const {
  const auto it = by_field.find(field);
  return it != by_field.end() && it->second->count() > 0;
}

MasterOptions add_master_options(CLI::App& app, MasterConfig& c, std::string& resume_dir) {
  app.set_config("--config", "", "TOML/INI file setting any flag (key = flag name without dashes); flags override it");
  MasterOptions options;
  visit_master_fields(c, [&](const char* name, FieldSection, const char* group, auto& field, const char* help,
                             const auto& range) {
    options.by_field[name] = add_field_option(app, name, field, help, range)->group(group);
  });
  std::string algorithms = "what searches:";
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    algorithms += (kind.name == algorithm_kinds().front().name ? " " : "; ") + kind.name + " (" + kind.help + ")";
    if (SearchSettings* settings = c.searches.find(kind.name)) settings->add_options(app, kind.group, options.by_field);
  }
  options.by_field["algorithm"] =
      add_field_option(app, "algorithm", c.algorithm, algorithms, Unbounded{})->group("Run");
  app.add_option("--resume", resume_dir, "continue the run in this folder from its last checkpoint")->group("Run");
  app.add_option("--initial-population", c.initial_population,
                 "beyond the paper: generation 0 from another run's population (its folder or checkpoint.json), "
                 "best first, or a genome file's one genome (e.g. a best.json), re-evaluated under this run's "
                 "settings; the rest random")
      ->group("GA");
  app.add_option("--body", c.body_file,
                 "beyond the paper: evolve on the robot of this URDF file (the paper's topology; "
                 "bipedevo-worker --export-urdf writes one) instead of the paper's biped built from each genome's "
                 "morphology genes")
      ->group("Model: body, world and controller (the paper's Table 1, the simulator)");
  app.add_option("--feet", c.body_feet,
                 "with --body: the links that are the feet, comma-separated (sided by where they start, paired "
                 "front to back), when the file's tree does not make them plain")
      ->delimiter(',')
      ->group("Model: body, world and controller (the paper's Table 1, the simulator)");
  app.add_option("--body-units", c.body_units,
                 "with --body: the file's units, \"si\" (metres and kilograms simulated as they are, gravity "
                 "9.8 m/s^2) or LENGTH,MASS: ul per unit of its lengths, um per unit of its masses")
      ->capture_default_str()
      ->group("Model: body, world and controller (the paper's Table 1, the simulator)");
  add_model_options(app, c.evaluation.model, /*selection_policy=*/true);
  return options;
}

void complete_from_options(MasterConfig& config, const MasterOptions& options) {
  if (!options.given("population")) return;
  GaConfig proportioned = config.ga;
  proportioned.proportion_to(config.ga.population);
  if (!options.given("survivors")) config.ga.survivors = proportioned.survivors;
  if (!options.given("crossover_pairs")) config.ga.crossover_pairs = proportioned.crossover_pairs;
  if (!options.given("mutated_copies")) config.ga.mutated_copies = proportioned.mutated_copies;
}

nlohmann::json to_json(const MasterConfig& c) {
  nlohmann::json j = results_json(c);
  j["run_id"] = run_id(c);
  j["results_fingerprint"] = results_fingerprint(c);
  visit_master_fields(c, [&](const char* name, FieldSection section, const char*, const auto& field, const char*,
                             const auto&) {
    if (section == FieldSection::kService) j["service"][name] = field_to_json(field);
  });
  return j;
}

MasterConfig master_config_from_json(const nlohmann::json& j) {
  try {
    MasterConfig c;
    if (!j.is_object()) throw std::invalid_argument("must be a JSON object");
    c.evaluation.model = j.at("model").get<ModelConfig>();
    if (const auto it = j.find("initial_population"); it != j.end()) {
      c.initial_population = it->at("from").get<std::string>();
    }
    if (const auto it = j.find("body"); it != j.end()) {
      c.evaluation.body = std::make_shared<const BodyPlan>(recorded_body(*it, "its body"));
    }
    // Results and GA fields must be there; service fields missing from an older file keep their defaults.
    if (const auto it = j.find("island_of"); it != j.end()) c.island_of = it->get<std::string>();
    for (const AlgorithmKind& kind : algorithm_kinds()) {  // the chosen search's section names it
      const auto it = kind.section.empty() ? j.end() : j.find(kind.section);
      if (it == j.end()) continue;
      if (!it->is_object()) throw std::invalid_argument(kind.section + " must be an object");
      c.algorithm = kind.name;
      if (const auto name = it->find("algorithm"); name != it->end()) field_from_json(*name, kind.section + ".", "algorithm", c.algorithm);
      if (SearchSettings* settings = c.searches.find(kind.name)) settings->from_json(*it);
    }
    static const nlohmann::json kNone = nlohmann::json::object();
    visit_master_fields(c, [&](const char* name, FieldSection section, const char*, auto& field, const char*,
                               const auto&) {
      if (section == FieldSection::kSession) return;
      const nlohmann::json& where = section == FieldSection::kResults ? j
                                    : section == FieldSection::kGa    ? j.at("ga")
                                    : section == FieldSection::kIslands ? (j.contains("islands") ? j.at("islands") : kNone)
                                                                        : j.at("service");
      if (const auto it = where.find(name); it != where.end()) {
        field_from_json(*it, "", name, field);
      } else if (section != FieldSection::kService && section != FieldSection::kIslands) {
        throw std::invalid_argument(std::string("missing field ") + name);
      }
    });
    return c;
  } catch (const std::exception& error) {
    throw std::invalid_argument(std::string("config.json: ") + error.what());
  }
}

std::string results_fingerprint(const MasterConfig& config) {
  nlohmann::json j = results_json(config);
  j["ga"].erase("generations");  // a run may be resumed with more generations
  if (const AlgorithmKind* kind = find_algorithm_kind(config.algorithm); kind != nullptr && !kind->budget.empty()) {
    j[kind->section].erase(kind->budget);  // or a larger budget (more batches, evaluations)
  }
  j.erase("model");                // named by settings_fingerprint, which ignores defaulted additions
  if (j.contains("initial_population")) j["initial_population"].erase("from");  // its genomes' digest names it
  if (j.contains("body")) j["body"].erase("urdf");                              // and the body's digest names it
  return digest_hex(j.dump());
}

void read_body(MasterConfig& config) {
  if (config.body_file.empty()) {
    if (!config.body_feet.empty()) throw std::invalid_argument("--feet names the feet of a --body file, and none is given");
    if (config.body_units != "si") throw std::invalid_argument("--body-units gives the units of a --body file, and none is given");
    return;
  }
  config.evaluation.body = std::make_shared<const BodyPlan>(
      load_urdf_body(config.body_file, config.body_feet, body_units_from_string(config.body_units)));
}

void read_initial_population(MasterConfig& config) {
  if (config.initial_population.empty()) return;
  config.initial_population = std::filesystem::absolute(config.initial_population);
  config.initial_genes =
      load_initial_population(config.initial_population, config.evaluation.controller,
                              genome_layout(config.evaluation), config.ga.population);
}

std::string run_id(const MasterConfig& config) {
  return to_string(config.evaluation.controller) + "-seed" + std::to_string(config.ga.seed);
}

}  // namespace bipedevo
