// The seam between the run driver and a search. A search is an Algorithm: asked for a batch of
// genomes, told their results, and it keeps its own state, files and checkpoint. drive() is
// the one loop that evaluates any of them. Every kind of run is registered by name in
// master/algorithms.cpp (--algorithm NAME), with the checks of the settings it owns.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "master/evaluator.h"
#include "master/progress.h"
#include "master/search_settings.h"

namespace bipedevo {

struct MasterConfig;

// A run the master can carry out: an Algorithm driven batch by batch, or a run of several
// (islands) that drives its own.
class Run {
 public:
  virtual ~Run() = default;
  // Runs to the end. Throws Interrupted (after the last complete batch is on disk) when the
  // evaluator is interrupted.
  virtual void run(Evaluator& evaluator) = 0;
  // The line the master logs once the run has finished.
  [[nodiscard]] virtual std::string summary() const = 0;
};

// What a search asks to have evaluated: the tasks (their genes owned by the search until it is
// told the results) and the settings they are evaluated under.
struct Batch {
  std::vector<EvaluationTask> tasks;
  EvaluationSettings settings;
};

class Algorithm : public Run {
 public:
  // Whether the search has spent its budget.
  [[nodiscard]] virtual bool done() const = 0;
  // The next batch. The search's state moves on only in tell(), so that a run stopped while a
  // batch is out resumes as if it had never been asked.
  virtual const Batch& ask() = 0;
  // The asked batch's results, in task order: the state moves on and the batch's files and
  // checkpoint are written (or handed to a thread that writes them).
  virtual void tell(const std::vector<EvaluationResult>& results, const Evaluator& evaluator) = 0;
  // Waits for files being written on another thread, rethrowing their error.
  virtual void settle() {}
  // Once done(): the run's last files (best.json) and the progress board's end.
  virtual void finish() = 0;

  // ask, evaluate, tell until done(); settle() before an error or interruption leaves.
  void run(Evaluator& evaluator) final;

  // Migration between islands of this search (IslandPool), for a kind whose `migrates` is set:
  // the batches told so far; its emigrants, the best `n` of what it holds, in the form its own
  // immigrate() reads (what a migrant is, each search says); and another island's emigrants,
  // taken before its next batch is asked (the state moves: the checkpoint after that batch
  // holds them). The defaults throw std::logic_error.
  [[nodiscard]] virtual int batches_told() const;
  [[nodiscard]] virtual nlohmann::json emigrants(int n) const;
  virtual void immigrate(const nlohmann::json& migrants);
};

// Several searches on one evaluator at once (islands): each asks for its next batch as soon as
// its last one is back and `ready(k)` says it may (the GA's islands wait for their migrants),
// every batch its own job (owner "island-KKK", genome ids made unique with island_genome_id);
// `told(k)` runs after search k is told a batch. Returns once every search is done; on an error
// or interruption every search settles first (errors but the first logged) and it rethrows.
void drive_together(std::span<Algorithm* const> searches, Evaluator& evaluator,
                    const std::function<bool(std::size_t)>& ready, const std::function<void(std::size_t)>& told);

// The genome ids an island's tasks carry to the evaluator: unique over the islands' open jobs.
[[nodiscard]] inline std::uint64_t island_genome_id(int island, std::uint64_t id) {
  return (static_cast<std::uint64_t>(island) << 40) | id;
}

// A kind of run, as --algorithm names it.
struct AlgorithmKind {
  std::string name;
  std::string help;
  // Its own settings, if it has any beyond the GA's seed: their defaults (their flags go to the
  // help's group `group`), config.json's section that records them and the name (`section`),
  // and the field a resume may raise (`budget`, left out of the results fingerprint).
  std::function<std::unique_ptr<SearchSettings>()> settings;
  std::string group;
  std::string section;
  std::string budget;
  // Whether islands of it may exchange migrants (its Algorithm says what a migrant is).
  bool migrates = false;
  // Refuses, naming them, the settings this kind cannot run with (std::invalid_argument).
  std::function<void(const MasterConfig&)> check;
  // Prepares the run's folder (a resume loads its checkpoint). Throws with the reason.
  std::function<std::unique_ptr<Run>(const MasterConfig&, ProgressBoard&)> make;
};

// Every registered kind (master/algorithms.cpp), and one by name (std::invalid_argument listing
// the names when there is none).
[[nodiscard]] const std::vector<AlgorithmKind>& algorithm_kinds();
[[nodiscard]] const AlgorithmKind& algorithm_kind(const std::string& name);
[[nodiscard]] const AlgorithmKind* find_algorithm_kind(const std::string& name);  // nullptr: none

}  // namespace bipedevo
