// A run of islands (--islands K): K runs of the paper's GA, island k on seed + k, in folders
// of their own under OUT/islands/, all evaluated by one evaluator at once. Each island's
// generation is one job; an island breeds its next generation as soon as its last one is back,
// so one island's slow genomes are covered by the others' work. Every M generations the best N
// genomes of each island replace the worst N of the island it sends to (IslandConfig): an island
// writes its emigrants to OUT/migrations/NNNN-from-KKK.json as soon as it has finished generation
// NNNN - 1, and the island they go to breeds generation NNNN once they are there: it waits for
// the one island that sends to it, never for all of them, and a resumed run takes the same
// migrants. Results are a function of the seed and the configuration: not of the workers, their
// failures or the order in which islands finish.
//
// Output folder: config.json (the run's), stats.csv (every island's generation g together, once
// all have finished it), generations/NNNN.json (the best island's best of generation NNNN, with
// "island"), best.json (the best island's best, likewise), islands/NNN/ (each an ordinary run
// folder), migrations/.
#pragma once

#include <array>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "master/algorithm.h"
#include "master/evolution.h"
#include "master/master_config.h"
#include "master/progress.h"

namespace bipedevo {

// Island k's folder under a run's folder.
[[nodiscard]] std::filesystem::path island_folder(const std::filesystem::path& out, int island);
// The file of the emigrants island `from` sends into generation (or batch) `generation`.
[[nodiscard]] std::filesystem::path emigrants_path(const std::filesystem::path& out, int generation, int from);
// Island k's configuration: the run's, with seed + k, one island, its own folder (and, under
// migration, island_of naming it). Without migration it is the single run of that seed.
[[nodiscard]] MasterConfig island_config(const MasterConfig& run, int island);

// One row of a run of islands' stats.csv: generation g of every island.
struct IslandsStats {
  int generation = 0;
  double best = 0, mean = 0, worst = 0;  // over every island's population (mean: of the islands' means)
  int evaluations = 0, cache_hits = 0;
  int best_island = 0;
  std::uint64_t best_id = 0;  // in the best island
  std::array<int, kStopReasonCount> stops{};  // over every island's population (not in stats.csv)
};
[[nodiscard]] IslandsStats combine_stats(const std::vector<const GenerationStats*>& islands);
[[nodiscard]] std::string islands_stats_csv_header();
[[nodiscard]] std::string islands_stats_csv_row(const IslandsStats& stats);

class IslandRun final : public Run {
 public:
  // Prepares the folder and every island (config.resume resumes each from its checkpoint).
  // Throws std::runtime_error / std::invalid_argument with the reason.
  IslandRun(const MasterConfig& config, ProgressBoard& board);

  // Runs every island to the last generation. Throws Interrupted (after every island's last
  // complete generation is on disk) when the evaluator is interrupted.
  void run(Evaluator& evaluator) override;
  [[nodiscard]] std::string summary() const override;

  [[nodiscard]] int islands() const { return static_cast<int>(islands_.size()); }
  [[nodiscard]] const Evolution& island(int k) const { return *islands_[static_cast<std::size_t>(k)]; }
  // The last row of stats.csv (every island finished).
  [[nodiscard]] const IslandsStats& last_stats() const { return stats_.back(); }

 private:
  // When island `from` has finished the generation before a migration: its best N, written to
  // migrations/NNNN-from-KKK.json (NNNN the generation they join) before it breeds again.
  void write_emigrants(int from);
  // The migrants island `to` breeds generation `generation` from, once the island that sends to
  // it has written them; nothing before.
  [[nodiscard]] std::optional<std::vector<Individual>> immigrants(int to, int generation) const;
  // Rows of stats.csv for the generations every island has finished, the best island's genome
  // file of each as generations/NNNN.json (the replay's), and the board's figures and history.
  void update_stats();
  void write_best() const;

  const MasterConfig& config_;
  ProgressBoard& board_;
  RunFolder folder_;
  std::deque<MasterConfig> configs_;  // a deque never relocates them (each Evolution holds one)
  std::deque<ProgressBoard> boards_;
  std::vector<std::unique_ptr<Evolution>> islands_;
  std::vector<IslandsStats> stats_;
};

}  // namespace bipedevo
