#include "master/islands.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/util/json_file.h"
#include "common/util/logging.h"

namespace bipedevo {

std::string to_string(Topology topology) { return topology == Topology::kRandom ? "random" : "ring"; }

void from_string(const std::string& text, Topology& topology) {
  if (text == "ring") {
    topology = Topology::kRing;
  } else if (text == "random") {
    topology = Topology::kRandom;
  } else {
    throw std::invalid_argument("topology must be ring or random, got \"" + text + "\"");
  }
}

std::vector<int> migration_targets(const IslandConfig& islands, std::uint64_t seed, int generation) {
  std::vector<int> order(static_cast<std::size_t>(islands.count));
  std::iota(order.begin(), order.end(), 0);
  if (islands.topology == Topology::kRandom) {
    // Fisher-Yates with the master's own distributions, on a stream of the seed and the generation.
    Random random(seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(generation)));
    for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[random.below(i + 1)]);
  }
  std::vector<int> targets(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) targets[static_cast<std::size_t>(order[i])] = order[(i + 1) % order.size()];
  return targets;
}

std::filesystem::path emigrants_path(const std::filesystem::path& out, int generation, int from) {
  return out / "migrations" / fmt::format("{:04d}-from-{:03d}.json", generation, from);
}

std::filesystem::path island_folder(const std::filesystem::path& out, int island) {
  return out / "islands" / fmt::format("{:03d}", island);
}

MasterConfig island_config(const MasterConfig& run, int island) {
  MasterConfig c = run;
  c.ga.seed = island_seed(run.ga.seed, island);
  c.islands = IslandConfig{.count = 1};
  c.out = island_folder(run.out, island);
  if (run.islands.migration_interval > 0) {
    c.island_of = fmt::format("island {} of {} of the run {}-seed{} (migration every {} generations, {} migrants, {})",
                              island, run.islands.count, to_string(run.evaluation.controller), run.ga.seed,
                              run.islands.migration_interval, run.islands.migrants, to_string(run.islands.topology));
  }
  return c;
}

IslandsStats combine_stats(const std::vector<const GenerationStats*>& islands) {
  IslandsStats s{.generation = islands.front()->generation, .best = islands.front()->best,
                 .worst = islands.front()->worst, .best_id = islands.front()->best_id};
  double mean_sum = 0;
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const GenerationStats& g = *islands[k];
    if (g.best > s.best) {
      s.best = g.best;
      s.best_island = static_cast<int>(k);
      s.best_id = g.best_id;
    }
    s.worst = std::min(s.worst, g.worst);
    for (std::size_t i = 0; i < s.stops.size(); ++i) s.stops[i] += g.stops[i];
    mean_sum += g.mean;
    s.evaluations += g.evaluations;
    s.cache_hits += g.cache_hits;
  }
  s.mean = mean_sum / static_cast<double>(islands.size());
  return s;
}

std::string islands_stats_csv_header() {
  return "generation,best,mean,worst,evaluations,cache_hits,best_island,best_id";
}

std::string islands_stats_csv_row(const IslandsStats& s) {
  return fmt::format("{},{:.9g},{:.9g},{:.9g},{},{},{},{}", s.generation, s.best, s.mean, s.worst, s.evaluations,
                     s.cache_hits, s.best_island, s.best_id);
}


IslandRun::IslandRun(const MasterConfig& config, ProgressBoard& board)
    : config_(config), board_(board), folder_(config, {"migrations", "generations"}, {"islands", "checkpoint.json"}) {
  const auto& out = config.out;
  folder_.refuse_another_configuration(config, "seed, controller, steps, GA, islands and model settings");
  folder_.write_config(config);
  islands_.reserve(static_cast<std::size_t>(config.islands.count));
  for (int k = 0; k < config.islands.count; ++k) {
    MasterConfig& island = configs_.emplace_back(island_config(config, k));
    // An island that never finished a generation starts afresh.
    island.resume = config.resume && std::filesystem::exists(island.out / "checkpoint.json");
    islands_.push_back(std::make_unique<Evolution>(island, boards_.emplace_back(), fmt::format("island {}: ", k)));
  }
  {
    const std::lock_guard lock(board_.mutex);
    board_.run_id = run_id(config);
    board_.controller = to_string(config.evaluation.controller);
    board_.out = out;
    board_.generations = config.ga.generations;
    const std::lock_guard island_lock(boards_.front().mutex);
    board_.stop_reasons = boards_.front().stop_reasons;
  }
  // A run stopped after an island's generation and before its emigrants' file: written now, from
  // the population the checkpoint holds (the one they would have left).
  for (int k = 0; k < islands(); ++k) write_emigrants(k);
  update_stats();
  {
    const std::lock_guard lock(board_.mutex);
    board_.generations_this_session = 0;  // those were done before this session
    board_.evaluations_before_session = 0;
    for (const auto& island : islands_) board_.evaluations_before_session += island->state().evaluations_total;
  }
}

void IslandRun::write_emigrants(int from) {
  const Evolution& island = *islands_[static_cast<std::size_t>(from)];
  const int generation = island.state().generations_done;
  if (!config_.islands.migrates_into(generation, config_.ga.generations)) return;
  const auto path = emigrants_path(config_.out, generation, from);
  if (std::filesystem::exists(path)) return;
  std::vector<Individual> best = island.state().population;
  sort_by_fitness(best);
  best.resize(std::min(best.size(), static_cast<std::size_t>(config_.islands.migrants)));
  const int to = migration_targets(config_.islands, config_.ga.seed, generation)[static_cast<std::size_t>(from)];
  const nlohmann::json j{{"generation", generation}, {"from", from}, {"to", to},
                         {"topology", to_string(config_.islands.topology)}, {"genomes", best}};
  write_file_atomically(path, j.dump() + "\n");
  log::get()->debug("island {}: its best {} leave for island {} (generation {})", from, best.size(), to, generation);
}

std::optional<std::vector<Individual>> IslandRun::immigrants(int to, int generation) const {
  const std::vector<int> targets = migration_targets(config_.islands, config_.ga.seed, generation);
  const auto from = static_cast<int>(std::find(targets.begin(), targets.end(), to) - targets.begin());
  const auto path = emigrants_path(config_.out, generation, from);
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const nlohmann::json j = read_json_file(path);
    if (j.at("to").get<int>() != to || j.at("generation").get<int>() != generation) {
      throw std::invalid_argument("it sends to island " + j.at("to").dump() + " at generation " +
                                  j.at("generation").dump() + ", not to island " + std::to_string(to) +
                                  " at generation " + std::to_string(generation));
    }
    return j.at("genomes").get<std::vector<Individual>>();
  } catch (const std::exception& error) {
    throw std::runtime_error(path.string() + ": " + error.what());
  }
}

void IslandRun::update_stats() {
  int complete = config_.ga.generations;
  for (const auto& island : islands_) complete = std::min(complete, island->state().generations_done);
  const auto before = stats_.size();
  if (static_cast<int>(before) >= complete && before > 0) return;
  std::vector<GenerationRow> rows;
  std::vector<double> best_genes;
  for (int g = static_cast<int>(before); g < complete; ++g) {
    std::vector<const GenerationStats*> islands;
    GenerationRow row{.migration = config_.islands.migrates_into(g, config_.ga.generations)};
    for (const auto& island : islands_) {
      islands.push_back(&island->state().stats[static_cast<std::size_t>(g)]);
      row.island_best.push_back(islands.back()->best);
    }
    const IslandsStats& s = stats_.emplace_back(combine_stats(islands));
    row.stats = GenerationStats{.generation = g, .best = s.best, .mean = s.mean,
                                .median = std::numeric_limits<double>::quiet_NaN(), .worst = s.worst,
                                .evaluations = s.evaluations, .cache_hits = s.cache_hits, .stops = s.stops,
                                .best_id = s.best_id};
    rows.push_back(std::move(row));
    // The best island's genome file of the generation (on disk once its writer is done with it).
    Evolution& best = *islands_[static_cast<std::size_t>(s.best_island)];
    best.settle();
    const std::string name = fmt::format("{:04d}.json", g);
    nlohmann::json file = read_json_file(island_folder(config_.out, s.best_island) / "generations" / name);
    file["island"] = s.best_island;
    write_file_atomically(config_.out / "generations" / name, file.dump(2) + "\n");
    best_genes = file.at("genes").get<std::vector<double>>();
  }
  std::string csv = islands_stats_csv_header() + "\n";
  for (const IslandsStats& s : stats_) csv += islands_stats_csv_row(s) + "\n";
  write_file_atomically(config_.out / "stats.csv", csv);
  std::array<std::uint64_t, kStopReasonCount> by_stop{};
  for (const ProgressBoard& island : boards_) {
    const std::lock_guard lock(island.mutex);
    for (std::size_t i = 0; i < by_stop.size(); ++i) by_stop[i] += island.evaluations_by_stop[i];
  }
  const std::lock_guard lock(board_.mutex);
  board_.generation = complete;
  board_.evaluations_by_stop = by_stop;
  board_.generations_this_session += static_cast<int>(rows.size());
  for (GenerationRow& row : rows) board_.history.push_back(std::move(row));
  if (!stats_.empty()) {
    board_.best = stats_.back().best;
    board_.mean = stats_.back().mean;
  }
  if (!best_genes.empty()) board_.best_genes = std::move(best_genes);
}

void IslandRun::write_best() const {
  const IslandsStats& last = stats_.back();
  // The best of every island's last population (its best.json): ties to the lower island.
  int best_island = 0;
  double best = 0;
  for (int k = 0; k < islands(); ++k) {
    const auto& population = island(k).state().population;
    const double fitness =
        std::max_element(population.begin(), population.end(), [](const Individual& a, const Individual& b) {
          return a.fitness() < b.fitness();
        })->fitness();
    if (k == 0 || fitness > best) {
      best = fitness;
      best_island = k;
    }
  }
  nlohmann::json j = read_json_file(island_folder(config_.out, best_island) / "best.json");
  j["island"] = best_island;
  write_file_atomically(config_.out / "best.json", j.dump(2) + "\n");
  log::get()->info("islands finished: best fitness {:.3f} (island {}) after {} generations", best, best_island,
                   last.generation + 1);
}

std::string IslandRun::summary() const {
  return fmt::format("run finished: best fitness {:.3f} after {} generations; results in {}", last_stats().best,
                     config_.ga.generations, config_.out.string());
}

void IslandRun::run(Evaluator& evaluator) {
  {
    const std::lock_guard lock(board_.mutex);
    board_.state = RunPhase::kEvaluating;
  }
  std::vector<Algorithm*> searches;
  for (const auto& island : islands_) searches.push_back(island.get());
  auto ready = [&](std::size_t k) {
    const int generation = islands_[k]->state().generations_done;
    if (!config_.islands.migrates_into(generation, config_.ga.generations)) return true;
    // Waits for the island that sends to this one (not for every island).
    auto sent = immigrants(static_cast<int>(k), generation);
    if (!sent) return false;
    islands_[k]->immigrate(std::move(*sent));
    return true;
  };
  auto told = [&](std::size_t k) {
    write_emigrants(static_cast<int>(k));  // before the island breeds from the population they leave
    update_stats();
  };
  drive_together(searches, evaluator, ready, told);
  for (const auto& island : islands_) island->finish();
  write_best();
  const std::lock_guard lock(board_.mutex);
  board_.state = RunPhase::kFinished;
  board_.generation = config_.ga.generations;
}

namespace {

// The GA's selection-policy rules: the cut-off projects from the survivors, so it needs them
// evaluated once and read by tournaments alone.
void check_cutoff(const MasterConfig& c) {
  const ModelConfig& model = c.evaluation.model;
  if (model.evaluation_cutoff_factor <= 0) return;
  if (model.evaluation_cutoff_factor < 1) {
    throw std::invalid_argument("--evaluation-cutoff-factor must be 0 (off) or at least 1, got " +
                                fmt::format("{}", model.evaluation_cutoff_factor) +
                                ": below 1 it would project every walk slower than the best survivor walked");
  }
  if (model.resampled_evaluation()) {
    throw std::invalid_argument("--evaluation-cutoff-factor cannot be used with --evaluation-noise-resample: "
                                "the survivors are re-evaluated, so no threshold is known before a generation");
  }
  if (c.ga.copy_source == CopySource::kPopulation) {
    throw std::invalid_argument("--evaluation-cutoff-factor cannot be used with --copy-source population: "
                                "the copies' tournaments read the fitness of genomes that did not survive");
  }
}

}  // namespace

AlgorithmKind ga_kind() {
  auto check = [](const MasterConfig& c) {
    check_cutoff(c);
    const IslandConfig& islands = c.islands;
    if (islands.count <= 1) return;
    const double genomes = static_cast<double>(islands.count) * c.ga.population;
    if (genomes > kMaxIslandGenomes) {
      throw std::invalid_argument(fmt::format("--islands {} of --population {} is {:.0f} genomes held in memory, more than {} "
                                              "(about 6 GB of decoupled genomes)",
                                              islands.count, c.ga.population, genomes, kMaxIslandGenomes));
    }
    if (islands.migration_interval > 0 && islands.migration_interval >= c.ga.generations) {
      throw std::invalid_argument("--migration-interval " + std::to_string(islands.migration_interval) +
                                  " with --generations " + std::to_string(c.ga.generations) +
                                  ": no migration would happen (the first is into generation " +
                                  std::to_string(islands.migration_interval) +
                                  "); give --migration-interval 0 for independent islands");
    }
    if (islands.migration_interval > 0 && islands.migrants > c.ga.population / 2) {
      throw std::invalid_argument("--migrants " + std::to_string(islands.migrants) + " is more than half of --population " +
                                  std::to_string(c.ga.population) + ": migrants replace an island's worst genomes, not most of it");
    }
  };
  auto make = [](const MasterConfig& c, ProgressBoard& board) -> std::unique_ptr<Run> {
    if (c.islands.count > 1) return std::make_unique<IslandRun>(c, board);
    return std::make_unique<Evolution>(c, board);
  };
  return {.name = "ga",
          .help = "the paper's GA (Sec. 4); with --islands, islands of it",
          .migrates = true,
          .check = check,
          .make = make};
}

}  // namespace bipedevo
