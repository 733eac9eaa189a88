// A MAP-Elites run (--algorithm map-elites): a batch of random genomes, then batches of mutated
// copies of elites drawn uniformly from the archive, every genome evaluated with its gait
// descriptors and put in its cell if it beats the cell's elite. The archive and everything else
// depend only on the seed and the configuration, whatever the workers; checkpointed after every
// batch, resumed byte for byte.
//
// Output folder: config.json; qd.csv (one row per batch: batch, evaluations so far, elites,
// coverage, qd_score, best, best_cell, inserted); archive.json (the shape and every elite, after
// every batch); elites/CCCCCC.json, each cell's elite as a genome file, rewritten in the batch
// it changes (bipedevo-worker --eval and --replay take them); checkpoint.json; at the end best.json.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "master/algorithm.h"
#include "master/archive.h"
#include "master/evaluator.h"
#include "master/master_config.h"
#include "master/progress.h"
#include "master/random.h"
#include "master/run_folder.h"

namespace bipedevo {

// One row of qd.csv.
struct BatchStats {
  int batch = 0;
  std::uint64_t evaluations = 0;  // so far, this batch's included
  std::size_t elites = 0;
  double coverage = 0, qd_score = 0, best = 0;
  std::size_t best_cell = 0;
  int inserted = 0;  // genomes of this batch that became elites
};
[[nodiscard]] std::string qd_csv_header();
[[nodiscard]] std::string qd_csv_row(const BatchStats& stats);

class MapElitesRun final : public Algorithm {
 public:
  // Prepares the folder as Evolution does (a fresh run refuses one with a checkpoint; a resume
  // loads it and refuses another configuration or archive shape). Throws with the reason.
  MapElitesRun(const MasterConfig& config, ProgressBoard& board);

  // The Algorithm: a batch at a time, its files and checkpoint written in tell().
  [[nodiscard]] bool done() const override { return batches_done_ >= total_batches(); }
  const Batch& ask() override;
  void tell(const std::vector<EvaluationResult>& results, const Evaluator& evaluator) override;
  void finish() override;
  [[nodiscard]] std::string summary() const override;

  // Migration: a migrant is an elite (genes, fitness, descriptors, its cell), the best N of the
  // archive by fitness (a tie to the lower cell), listed in cell order as archive.json lists
  // them; an immigrant goes into its cell if it beats the cell's elite, as an evaluated genome
  // does. Its genome id stays the one its own island gave it.
  [[nodiscard]] int batches_told() const override { return batches_done_; }
  [[nodiscard]] nlohmann::json emigrants(int n) const override;
  void immigrate(const nlohmann::json& migrants) override;

  [[nodiscard]] const GridArchive& archive() const { return archive_; }
  [[nodiscard]] const std::vector<BatchStats>& rows() const { return rows_; }

 private:
  [[nodiscard]] int total_batches() const { return 1 + settings_.batches; }
  [[nodiscard]] EvaluationSettings batch_settings(int batch) const;
  // The next batch's genomes, drawn with `random` (a copy: the state moves on only once it is done).
  [[nodiscard]] std::vector<Elite> breed(int batch, Random& random, std::uint64_t& next_id) const;
  void save(const std::filesystem::path& checkpoint) const;
  // The genome file of CELL's elite (bipedevo-worker --eval takes it), and writing it to elites/.
  [[nodiscard]] std::string elite_file(std::size_t cell, const Elite& elite) const;
  void write_elite(std::size_t cell, const Elite& elite) const;
  void show(const BatchStats& stats, const std::vector<EvaluationResult>& results);

  const MasterConfig& config_;
  const MapElitesConfig& settings_;  // config_'s
  ProgressBoard& board_;
  RunFolder folder_;
  std::string fingerprint_;
  GridArchive archive_;
  Random random_;
  std::uint64_t next_id_ = 0;
  int batches_done_ = 0;
  std::vector<BatchStats> rows_;
  std::set<std::size_t> immigrated_;  // cells immigrants took since the last tell (their files)
  // Between ask() and tell(): the batch's genomes and the draws that made them.
  struct Asked {
    std::vector<Elite> genomes;
    Random random{1};
    std::uint64_t next_id = 0;
    Batch batch;
  };
  std::optional<Asked> asked_;
};

}  // namespace bipedevo
