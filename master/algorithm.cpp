#include "master/algorithm.h"

#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/util/logging.h"

namespace bipedevo {

void Algorithm::run(Evaluator& evaluator) {
  try {
    while (!done()) {
      const Batch& batch = ask();
      tell(evaluator.evaluate(batch.tasks, batch.settings), evaluator);
    }
    settle();
  } catch (...) {
    settle();  // the last completed batch's checkpoint on disk (or its write's error) first
    throw;
  }
  finish();
}

int Algorithm::batches_told() const { throw std::logic_error("this search has no migration"); }
nlohmann::json Algorithm::emigrants(int) const { throw std::logic_error("this search has no migration"); }
void Algorithm::immigrate(const nlohmann::json&) { throw std::logic_error("this search has no migration"); }

void drive_together(std::span<Algorithm* const> searches, Evaluator& evaluator,
                    const std::function<bool(std::size_t)>& ready, const std::function<void(std::size_t)>& told) {
  std::map<Evaluator::JobId, std::size_t> open;  // job -> search
  std::vector<bool> asked(searches.size(), false);
  try {
    for (;;) {
      for (std::size_t k = 0; k < searches.size(); ++k) {
        if (asked[k] || searches[k]->done() || !ready(k)) continue;
        const Batch& batch = searches[k]->ask();
        std::vector<EvaluationTask> tasks = batch.tasks;
        for (EvaluationTask& task : tasks) task.genome_id = island_genome_id(static_cast<int>(k), task.genome_id);
        open.emplace(evaluator.submit(tasks, batch.settings, fmt::format("island-{:03d}", k)), k);
        asked[k] = true;
      }
      if (open.empty()) {
        for (const Algorithm* search : searches) {
          if (!search->done()) throw std::logic_error("the searches wait for each other: none can ask for a batch");
        }
        break;  // every search done
      }
      std::vector<Evaluator::JobId> jobs;
      for (const auto& [job, k] : open) jobs.push_back(job);
      for (const Evaluator::JobId job : evaluator.wait_finished(jobs)) {
        const std::size_t k = open.at(job);
        open.erase(job);
        searches[k]->tell(evaluator.take(job), evaluator);
        asked[k] = false;
        told(k);
      }
    }
    for (Algorithm* search : searches) search->settle();
  } catch (...) {
    // Every search's last completed batch on disk first (errors but the first dropped).
    for (Algorithm* search : searches) {
      try {
        search->settle();
      } catch (const std::exception& error) {
        log::get()->error("{}", error.what());
      }
    }
    throw;
  }
}

const AlgorithmKind* find_algorithm_kind(const std::string& name) {
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

const AlgorithmKind& algorithm_kind(const std::string& name) {
  std::string names;
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    if (kind.name == name) return kind;
    names += (names.empty() ? "" : ", ") + kind.name;
  }
  throw std::invalid_argument("--algorithm must be one of " + names + ", got \"" + name + "\"");
}

}  // namespace bipedevo
