#include "master/run_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/util/digest.h"
#include "common/util/json_file.h"

namespace bipedevo {
namespace {

constexpr int kCheckpointVersion = 2;  // 2: fitness cache mark, cache hits, breed time

std::string checksum(const std::string& text) { return digest_hex(text); }

}  // namespace

// "stops" counts the reasons in StopReason's order; trailing zero counts past the first five are
// left out (and read back as 0), so checkpoints of runs without the cut-off stay as they were.
void to_json(nlohmann::json& j, const GenerationStats& s) {
  std::size_t kept = s.stops.size();
  while (kept > static_cast<std::size_t>(StopReason::kHopeless) && s.stops[kept - 1] == 0) --kept;
  j = {{"generation", s.generation}, {"best", s.best},
       {"mean", s.mean},             {"median", s.median},
       {"worst", s.worst},           {"evaluations", s.evaluations},
       {"cache_hits", s.cache_hits}, {"stops", std::vector<int>(s.stops.begin(), s.stops.begin() + kept)},
       {"best_id", s.best_id}};
}

void from_json(const nlohmann::json& j, GenerationStats& s) {
  j.at("generation").get_to(s.generation);
  j.at("best").get_to(s.best);
  j.at("mean").get_to(s.mean);
  j.at("median").get_to(s.median);
  j.at("worst").get_to(s.worst);
  j.at("evaluations").get_to(s.evaluations);
  j.at("cache_hits").get_to(s.cache_hits);
  const auto stops = j.at("stops").get<std::vector<int>>();
  if (stops.size() > s.stops.size()) throw std::invalid_argument("stats: more stop counts than stop reasons");
  s.stops = {};
  std::copy(stops.begin(), stops.end(), s.stops.begin());
  j.at("best_id").get_to(s.best_id);
}
// With defaults: checkpoints written before eval_cpu_seconds existed still load.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GenerationTiming, generation, evaluations, eval_seconds, wall_seconds,
                                                breed_seconds, eval_cpu_seconds)

void to_json(nlohmann::json& j, const Individual& individual) {
  j = {{"id", individual.id}, {"genes", individual.genes}, {"origin", to_string(individual.origin)}};
  if (individual.result) {
    j["fitness"] = individual.result->fitness;
    j["steps"] = individual.result->steps;
    j["stop"] = to_string(individual.result->stop);
  }
}

void from_json(const nlohmann::json& j, Individual& individual) {
  j.at("id").get_to(individual.id);
  j.at("genes").get_to(individual.genes);
  from_string(j.at("origin").get<std::string>(), individual.origin);
  if (j.contains("fitness")) {
    individual.result = EvaluationResult{.fitness = j.at("fitness").get<double>(),
                                         .steps = j.at("steps").get<int>(),
                                         .stop = stop_reason_from_string(j.at("stop").get<std::string>())};
  }
}

void to_json(nlohmann::json& j, const RunState& state) {
  j = {{"version", kCheckpointVersion},        {"run_id", state.run_id},
       {"config_fingerprint", state.config_fingerprint}, {"generations_done", state.generations_done},
       {"random", state.random.state()},       {"next_id", state.next_id},
       {"evaluations_total", state.evaluations_total},   {"cache_entries", state.cache_entries},
       {"cache_digest", state.cache_digest},   {"population", state.population},
       {"stats", state.stats},                 {"timing", state.timing}};
}

void from_json(const nlohmann::json& j, RunState& state) {
  j.at("run_id").get_to(state.run_id);
  j.at("config_fingerprint").get_to(state.config_fingerprint);
  j.at("generations_done").get_to(state.generations_done);
  state.random = Random::from_state(j.at("random").get<std::string>());
  j.at("next_id").get_to(state.next_id);
  j.at("evaluations_total").get_to(state.evaluations_total);
  j.at("cache_entries").get_to(state.cache_entries);
  j.at("cache_digest").get_to(state.cache_digest);
  j.at("population").get_to(state.population);
  j.at("stats").get_to(state.stats);
  j.at("timing").get_to(state.timing);
}

GenerationStats compute_stats(int generation, const std::vector<Individual>& population, int evaluations,
                              int cache_hits) {
  GenerationStats s{.generation = generation, .evaluations = evaluations, .cache_hits = cache_hits};
  std::vector<double> fitness;
  fitness.reserve(population.size());
  double sum = 0;
  const Individual* best = nullptr;
  for (const Individual& individual : population) {
    fitness.push_back(individual.fitness());
    sum += individual.fitness();
    if (individual.result) ++s.stops[static_cast<std::size_t>(individual.result->stop)];
    if (best == nullptr || individual.fitness() > best->fitness()) best = &individual;
  }
  std::sort(fitness.begin(), fitness.end());
  const std::size_t n = fitness.size();
  s.best = fitness.back();
  s.worst = fitness.front();
  s.mean = sum / static_cast<double>(n);
  s.median = n % 2 == 1 ? fitness[n / 2] : 0.5 * (fitness[n / 2 - 1] + fitness[n / 2]);
  s.best_id = best->id;
  return s;
}

void save_checkpoint(const std::filesystem::path& path, const RunState& state) {
  const nlohmann::json body = state;
  const std::string text = body.dump();
  const nlohmann::json file = {{"checksum", checksum(text)}, {"body", text}};
  write_file_atomically(path, file.dump() + "\n");
}

RunState load_checkpoint(const std::filesystem::path& path) {
  nlohmann::json file;
  try {
    file = read_json_file(path);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("checkpoint refused: ") + error.what());
  }
  auto fail = [&](const std::string& why) -> std::runtime_error {
    return std::runtime_error("checkpoint refused: " + path.string() + ": " + why);
  };
  if (!file.is_object() || !file.contains("checksum") || !file.contains("body") || !file["body"].is_string()) {
    throw fail("not a bipedevo checkpoint (no checksum/body)");
  }
  const std::string text = file["body"].get<std::string>();
  if (checksum(text) != file["checksum"]) throw fail("checksum mismatch: the file is corrupt");
  try {
    const nlohmann::json body = nlohmann::json::parse(text);
    if (body.at("version") != kCheckpointVersion) throw fail("unsupported checkpoint version " + body.at("version").dump());
    RunState state = body.get<RunState>();
    if (static_cast<int>(state.stats.size()) != state.generations_done || state.population.empty()) {
      throw fail("inconsistent: " + std::to_string(state.stats.size()) + " statistics rows for " +
                 std::to_string(state.generations_done) + " generations");
    }
    for (const Individual& individual : state.population) {
      if (!individual.result) throw fail("genome " + std::to_string(individual.id) + " has no fitness");
    }
    return state;
  } catch (const nlohmann::json::exception& error) {
    throw fail(std::string("malformed content: ") + error.what());
  } catch (const std::invalid_argument& error) {
    throw fail(std::string("malformed content: ") + error.what());
  }
}

std::vector<std::vector<double>> load_initial_population(const std::filesystem::path& path, Controller controller,
                                                         const GenomeLayout& layout, int population) {
  const std::filesystem::path file = std::filesystem::is_directory(path) ? path / "checkpoint.json" : path;
  auto fail = [&](const std::string& why) {
    return std::invalid_argument("--initial-population " + path.string() + ": " + why);
  };
  nlohmann::json content;
  try {
    if (std::filesystem::is_regular_file(file)) content = read_json_file(file);
  } catch (const std::exception& error) {
    throw fail(error.what());
  }
  if (content.is_object() && content.contains("genes")) {
    GenomeFile genome;
    try {
      genome = genome_file_from_json(content);
    } catch (const std::exception& error) {
      throw fail(error.what());
    }
    if (genome.controller != controller) {
      throw fail("a " + to_string(genome.controller) + " genome, not a " + to_string(controller) + " one");
    }
    try {
      validate_genes(genome.genes, controller, layout.pairs, layout.leg_joints);
    } catch (const std::exception& error) {
      throw fail(error.what());
    }
    return {std::move(genome.genes)};
  }
  RunState state;
  try {
    state = load_checkpoint(file);
  } catch (const std::exception& error) {
    throw fail(error.what());
  }
  if (std::cmp_greater(state.population.size(), population)) {
    throw fail(std::to_string(state.population.size()) + " genomes, more than --population " +
               std::to_string(population));
  }
  sort_by_fitness(state.population);
  std::vector<std::vector<double>> genes;
  genes.reserve(state.population.size());
  for (Individual& individual : state.population) {
    try {
      validate_genes(individual.genes, controller, layout.pairs, layout.leg_joints);
    } catch (const std::exception& error) {
      throw fail("genome " + std::to_string(individual.id) + ": " + error.what());
    }
    genes.push_back(std::move(individual.genes));
  }
  return genes;
}

std::string run_genome_text(const GenomeFile& file, std::uint64_t genome_id, const EvaluationResult* result,
                            const nlohmann::json& extra) {
  nlohmann::json j = to_json(file);
  j.update(extra);
  j["genome_id"] = genome_id;
  j["steps"] = result != nullptr ? result->steps : 0;
  j["stop"] = result != nullptr ? to_string(result->stop) : "";
  return j.dump(2) + "\n";
}

}  // namespace bipedevo
