// Islands of any registered search other than the GA (--algorithm map-elites or cmaes with
// --islands K --migration-interval 0): K runs of it, island k on seed + k in OUT/islands/KKK/,
// each an ordinary run folder and byte for byte the single run of its seed, all evaluated at
// once by one evaluator (drive_together), so one island's slow batch is covered by the others'
// work. With --migration-interval M (a search whose kind migrates): as soon as an island has
// been told batch B - 1, B a multiple of M, its best --migrants N (its Algorithm::emigrants) go
// to OUT/migrations/BBBB-from-KKK.json, and the island they go to (--topology) takes them before
// it asks for batch B: it waits for that one island, never for all, and for nothing once that
// island has finished with fewer batches (a CMA-ES island after a restart). A resumed run takes
// the same migrants, so results stay a function of the seed and the configuration.
//
// Output folder: config.json (the run's), islands/KKK/ (each island's own files), migrations/
// (with migration), and once
// every island is done islands.csv (island, seed, best fitness; empty for a map whose archive
// stayed empty) and best.json (the best island's best.json, with "island"; ties to the lower
// island).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "master/algorithm.h"
#include "master/master_config.h"
#include "master/run_folder.h"

namespace bipedevo {

class IslandPool final : public Run {
 public:
  // Prepares the folder and every island (config.resume resumes each one that has a checkpoint).
  // Throws std::runtime_error / std::invalid_argument with the reason.
  IslandPool(const MasterConfig& config, ProgressBoard& board);
  void run(Evaluator& evaluator) override;
  [[nodiscard]] std::string summary() const override;

 private:
  void write_results();
  // Island `from`'s emigrants into its next batch, if a migration is due and its file is missing.
  void write_emigrants(int from) const;
  // Before island `to` asks for its next batch: takes the migrants due, if any. False while the
  // island that sends them has not sent them yet.
  [[nodiscard]] bool take_immigrants(int to);

  const MasterConfig& config_;
  ProgressBoard& board_;
  RunFolder folder_;
  std::deque<MasterConfig> configs_;  // a deque never relocates them (each island holds one)
  std::deque<ProgressBoard> boards_;
  std::vector<std::unique_ptr<Run>> runs_;
  std::vector<Algorithm*> searches_;  // runs_, as the searches they are
  double best_ = 0;
  int best_island_ = 0;
};

}  // namespace bipedevo
