#include "master/run_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/util/digest.h"
#include "common/util/json_file.h"

namespace bipedevo {
namespace {

constexpr int kCheckpointVersion = 2;  // 2: fitness cache mark, cache hits, breed time

std::string checksum(const std::string& text) { return digest_hex(text); }

nlohmann::json individual_to_json(const Individual& individual) {
  nlohmann::json j = {{"id", individual.id}, {"genes", individual.genes}, {"origin", individual.origin}};
  if (individual.result) {
    j["fitness"] = individual.result->fitness;
    j["steps"] = individual.result->steps;
    j["stop"] = to_string(individual.result->stop);
  }
  return j;
}

Individual individual_from_json(const nlohmann::json& j) {
  Individual individual;
  individual.id = j.at("id").get<std::uint64_t>();
  individual.genes = j.at("genes").get<std::vector<double>>();
  individual.origin = j.at("origin").get<std::string>();
  if (j.contains("fitness")) {
    individual.result = EvaluationResult{.fitness = j.at("fitness").get<double>(),
                                         .steps = j.at("steps").get<int>(),
                                         .stop = stop_reason_from_string(j.at("stop").get<std::string>())};
  }
  return individual;
}

}  // namespace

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
  nlohmann::json body;
  body["version"] = kCheckpointVersion;
  body["run_id"] = state.run_id;
  body["config_fingerprint"] = state.config_fingerprint;
  body["generations_done"] = state.generations_done;
  body["random"] = state.random.state();
  body["next_id"] = state.next_id;
  body["evaluations_total"] = state.evaluations_total;
  body["cache_entries"] = state.cache_entries;
  body["cache_digest"] = state.cache_digest;
  auto& population = body["population"] = nlohmann::json::array();
  for (const Individual& individual : state.population) population.push_back(individual_to_json(individual));
  auto& stats = body["stats"] = nlohmann::json::array();
  for (const GenerationStats& s : state.stats) {
    stats.push_back({{"generation", s.generation}, {"best", s.best}, {"mean", s.mean}, {"median", s.median},
                     {"worst", s.worst}, {"evaluations", s.evaluations}, {"cache_hits", s.cache_hits}, {"stops", s.stops}, {"best_id", s.best_id}});
  }
  auto& timing = body["timing"] = nlohmann::json::array();
  for (const GenerationTiming& t : state.timing) {
    timing.push_back({{"generation", t.generation}, {"evaluations", t.evaluations}, {"eval_seconds", t.eval_seconds},
                      {"wall_seconds", t.wall_seconds}, {"breed_seconds", t.breed_seconds}});
  }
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
    RunState state;
    state.run_id = body.at("run_id").get<std::string>();
    state.config_fingerprint = body.at("config_fingerprint").get<std::string>();
    state.generations_done = body.at("generations_done").get<int>();
    state.random = Random::from_state(body.at("random").get<std::string>());
    state.next_id = body.at("next_id").get<std::uint64_t>();
    state.evaluations_total = body.at("evaluations_total").get<std::uint64_t>();
    state.cache_entries = body.at("cache_entries").get<std::uint64_t>();
    state.cache_digest = body.at("cache_digest").get<std::uint64_t>();
    for (const auto& j : body.at("population")) state.population.push_back(individual_from_json(j));
    for (const auto& j : body.at("stats")) {
      GenerationStats s;
      s.generation = j.at("generation").get<int>();
      s.best = j.at("best").get<double>();
      s.mean = j.at("mean").get<double>();
      s.median = j.at("median").get<double>();
      s.worst = j.at("worst").get<double>();
      s.evaluations = j.at("evaluations").get<int>();
      s.cache_hits = j.at("cache_hits").get<int>();
      s.stops = j.at("stops").get<std::array<int, kStopReasonCount>>();
      s.best_id = j.at("best_id").get<std::uint64_t>();
      state.stats.push_back(s);
    }
    for (const auto& j : body.at("timing")) {
      state.timing.push_back(GenerationTiming{.generation = j.at("generation").get<int>(),
                                              .evaluations = j.at("evaluations").get<int>(),
                                              .eval_seconds = j.at("eval_seconds").get<double>(),
                                              .wall_seconds = j.at("wall_seconds").get<double>(),
                                              .breed_seconds = j.at("breed_seconds").get<double>()});
    }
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

}  // namespace bipedevo
