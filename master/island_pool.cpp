#include "master/island_pool.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "master/islands.h"

namespace bipedevo {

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
  drive_together(searches_, evaluator, [](std::size_t) { return true; }, told);
  write_results();
  const std::lock_guard lock(board_.mutex);
  board_.state = RunPhase::kFinished;
  board_.generation = config_.islands.count;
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
