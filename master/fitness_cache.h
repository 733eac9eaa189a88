// Never evaluate the same genome twice in a run: genes have two decimals, so crossover
// and mutation breed exact copies of genomes already scored. The cache maps a genome's genes to
// its result; a run's settings are fixed (resume refuses others), so the genes are the key.
// Evaluation is deterministic, so answering from the cache changes no result, only the count
// of evaluations (stats.csv counts the hits).
//
// The cache lives in memory and in an append-only file in the output folder (fitness-cache.bin,
// the entries of every complete generation). The checkpoint records how many entries are
// complete and their digest, so that --resume reloads exactly the cache an uninterrupted run
// would have and drops what an interrupted generation appended.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>

#include "common/sim/evaluation.h"

namespace bipedevo {

class FitnessCache {
 public:
  // What the checkpoint records.
  struct Mark {
    std::uint64_t entries = 0;
    std::uint64_t digest = 0;  // FNV-1a over the entries' bytes, in file order
  };

  // A fresh cache for genomes of `genome_length` genes, stored at `path` (created or emptied).
  FitnessCache(std::filesystem::path path, int genome_length);
  // The cache of a run resumed at `mark`: loads that many entries from `path`, checks their
  // digest and cuts off the rest. Throws std::runtime_error naming the path and the problem.
  FitnessCache(std::filesystem::path path, int genome_length, const Mark& mark);
  ~FitnessCache();
  FitnessCache(const FitnessCache&) = delete;
  FitnessCache& operator=(const FitnessCache&) = delete;

  // The result of this genome, if it was evaluated before in this run.
  [[nodiscard]] std::optional<EvaluationResult> find(std::span<const double> genes) const;
  // Records a result (sealed with the next seal, on disk once appended). Genes that are not exactly
  // round_gene() hundredths are not cached (they cannot be keyed exactly).
  void insert(std::span<const double> genes, const EvaluationResult& result);
  // The entries inserted since the last seal, encoded, and the mark that includes them (what the
  // checkpoint records once they are on disk).
  struct Sealed {
    std::string entries;
    Mark mark;
  };
  Sealed seal();
  // Appends sealed entries to the file and syncs it. Touches only the file, so one other thread
  // may call it while this one goes on finding and inserting; sealed batches in seal order.
  void append(const std::string& entries);
  // seal() and append() at once; returns the mark.
  Mark flush();
  [[nodiscard]] std::size_t size() const { return map_.size(); }

 private:
  [[nodiscard]] std::optional<std::string> key(std::span<const double> genes) const;
  void open_for_append();

  std::filesystem::path path_;
  int genome_length_;
  std::unordered_map<std::string, EvaluationResult> map_;
  std::string pending_;  // encoded entries not yet sealed
  Mark mark_;            // of what is sealed
  std::FILE* file_ = nullptr;
};

}  // namespace bipedevo
