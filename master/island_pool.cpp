#include "master/island_pool.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>

#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "master/islands.h"

namespace bipedevo {

namespace {

// The pool's batches are unbounded: a search says when it is done.
constexpr int kNoLastBatch = std::numeric_limits<int>::max();

}  // namespace

IslandPool::IslandPool(const MasterConfig& config, ProgressBoard& board)
    : config_(config), board_(board), folder_(config, {}, {"islands", "checkpoint.json"}) {
  folder_.refuse_another_configuration(config, "seed, algorithm and its settings, islands and model settings");
  folder_.write_config(config);
  const AlgorithmKind& kind = algorithm_kind(config.algorithm);
  for (int k = 0; k < config.islands.count; ++k) {
    MasterConfig& island = configs_.emplace_back(island_config(config, k));
    island.resume = config.resume && std::filesystem::exists(checkpoint_path(island.out));
    runs_.push_back(kind.make(island, boards_.emplace_back()));
    auto* search = dynamic_cast<Algorithm*>(runs_.back().get());
    if (search == nullptr) throw std::invalid_argument("--algorithm " + config.algorithm + " cannot be an island");
    searches_.push_back(search);
  }
  // A run stopped after an island's batch and before its emigrants' file: written now, from the
  // state its checkpoint restored.
  for (int k = 0; k < config.islands.count; ++k) write_emigrants(k);
  const std::lock_guard lock(board_.mutex);
  board_.run_id = run_id(config);
  board_.controller = to_string(config.evaluation.controller);
  board_.out = config.out;
  board_.generations = config.islands.count;  // the board counts islands done
}

void IslandPool::run(Evaluator& evaluator) {
  {
    const std::lock_guard lock(board_.mutex);
    board_.state = RunPhase::kEvaluating;
  }
  auto told = [&](std::size_t k) {
    write_emigrants(static_cast<int>(k));  // before the island asks again
    if (!searches_[k]->done()) return;
    searches_[k]->settle();
    searches_[k]->finish();
    log::get()->info("island {}: {}", k, searches_[k]->summary());
    const std::lock_guard lock(board_.mutex);
    ++board_.generation;
    ++board_.generations_this_session;
  };
  // An island finished before a stop is finished again: its files are a function of its state.
  for (std::size_t k = 0; k < searches_.size(); ++k) {
    if (searches_[k]->done()) searches_[k]->finish();
  }
  drive_together(searches_, evaluator, [&](std::size_t k) { return take_immigrants(static_cast<int>(k)); }, told);
  write_results();
  const std::lock_guard lock(board_.mutex);
  board_.state = RunPhase::kFinished;
  board_.generation = config_.islands.count;
}

void IslandPool::write_emigrants(int from) const {
  const Algorithm& island = *searches_[static_cast<std::size_t>(from)];
  const int batch = island.batches_told();
  if (!config_.islands.migrates_into(batch, kNoLastBatch)) return;
  const auto path = emigrants_path(config_.out, batch, from);
  if (std::filesystem::exists(path)) return;
  const int to = migration_targets(config_.islands, config_.ga.seed, batch)[static_cast<std::size_t>(from)];
  std::filesystem::create_directories(path.parent_path());
  const nlohmann::json j{{"batch", batch}, {"from", from}, {"to", to}, {"topology", to_string(config_.islands.topology)},
                         {"migrants", island.emigrants(config_.islands.migrants)}};
  write_file_atomically(path, j.dump() + "\n");
  log::get()->debug("island {}: its best {} leave for island {} (batch {})", from, config_.islands.migrants, to, batch);
}

bool IslandPool::take_immigrants(int to) {
  Algorithm& island = *searches_[static_cast<std::size_t>(to)];
  const int batch = island.batches_told();
  if (!config_.islands.migrates_into(batch, kNoLastBatch)) return true;
  const std::vector<int> targets = migration_targets(config_.islands, config_.ga.seed, batch);
  const auto from = static_cast<int>(std::find(targets.begin(), targets.end(), to) - targets.begin());
  const auto path = emigrants_path(config_.out, batch, from);
  if (!std::filesystem::exists(path)) {
    const Algorithm& sender = *searches_[static_cast<std::size_t>(from)];
    return sender.done() && sender.batches_told() < batch;  // it finished before this migration
  }
  try {
    const nlohmann::json j = read_json_file(path);
    if (j.at("to").get<int>() != to || j.at("batch").get<int>() != batch) {
      throw std::invalid_argument("it sends to island " + j.at("to").dump() + " at batch " + j.at("batch").dump() +
                                  ", not to island " + std::to_string(to) + " at batch " + std::to_string(batch));
    }
    island.immigrate(j.at("migrants"));
  } catch (const std::exception& error) {
    throw std::runtime_error(path.string() + ": " + error.what());
  }
  return true;
}

void IslandPool::write_results() {
  std::string table = "island,seed,best\n";
  nlohmann::json best;
  for (int k = 0; k < config_.islands.count; ++k) {
    const MasterConfig& island = configs_[static_cast<std::size_t>(k)];
    if (!std::filesystem::exists(island.out / "best.json")) {  // a map whose archive stayed empty
      table += fmt::format("{},{},\n", k, island.ga.seed);
      continue;
    }
    nlohmann::json file = read_json_file(island.out / "best.json");
    const double fitness = file.at("fitness").get<double>();
    table += fmt::format("{},{},{:.9g}\n", k, island.ga.seed, fitness);
    if (best.is_null() || fitness > best_) {
      best_ = fitness;
      best_island_ = k;
      best = std::move(file);
    }
  }
  write_file_atomically(config_.out / "islands.csv", table);
  if (best.is_null()) return;
  best["island"] = best_island_;
  write_file_atomically(config_.out / "best.json", best.dump(2) + "\n");
}

std::string IslandPool::summary() const {
  return fmt::format("run finished: {} islands of {}, best fitness {:.3f} (island {}); results in {}",
                     config_.islands.count, config_.algorithm, best_, best_island_, config_.out.string());
}

}  // namespace bipedevo
