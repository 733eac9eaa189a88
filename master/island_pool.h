// Islands of any registered search other than the GA (--algorithm map-elites or cmaes with
// --islands K --migration-interval 0): K runs of it, island k on seed + k in OUT/islands/KKK/,
// each an ordinary run folder and byte for byte the single run of its seed, all evaluated at
// once by one evaluator (drive_together), so one island's slow batch is covered by the others'
// work. No migration: what a migrant is has been said for the GA alone (master/islands.h).
//
// Output folder: config.json (the run's), islands/KKK/ (each island's own files), and once
// every island is done islands.csv (island, seed, best fitness; empty for a map whose archive
// stayed empty) and best.json (the best island's best.json, with "island"; ties to the lower
// island).
#pragma once

#include <deque>
#include <memory>
#include <vector>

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
