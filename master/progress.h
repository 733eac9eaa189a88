// What the run has reached, as the progress socket, the metrics and the progress line report it.
// Written by the run between generations under `mutex`; read under it by the status and metrics
// threads at any moment.
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "master/evaluator.h"
#include "master/run_state.h"

namespace bipedevo {

// Where the run is, as the progress socket names it.
enum class RunPhase { kStarting, kWaitingForWorkers, kEvaluating, kFinished, kServing };
[[nodiscard]] std::string to_string(RunPhase phase);

// One completed generation, as the dashboard draws it.
struct GenerationRow {
  GenerationStats stats;
  double diversity = std::numeric_limits<double>::quiet_NaN();  // NaN: unknown (before a resume)
  int distinct = 0;                                             // 0: unknown
  std::vector<double> island_best;  // a run of islands: each island's best, by island
  bool migration = false;           // a run of islands: migrants arrived in this generation's parents
};

// The population's spread: mean over all pairs of the RMS difference of their genes (pairs of
// kDiversitySample evenly spaced individuals in a larger population), and the number of distinct
// genomes.
struct Diversity {
  double mean_distance = 0;
  int distinct = 0;
};
inline constexpr std::size_t kDiversitySample = 400;
[[nodiscard]] Diversity population_diversity(const std::vector<Individual>& population);

struct ProgressBoard {
  mutable std::mutex mutex;
  std::string run_id;
  std::string controller;
  int generation = 0;   // being evaluated; == generations when finished
  int generations = 0;
  int generations_this_session = 0;  // completed since this process started (for the ETA)
  double best = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> best_genes;
  std::uint64_t evaluations_before_session = 0;  // done by earlier sessions (resume)
  RunPhase state = RunPhase::kStarting;
  std::filesystem::path out;                 // the run's folder (generations/NNNN.json)
  int stop_reasons = kStopReasonCount;       // the first N of StopReason the run's walks can end by
  std::vector<GenerationRow> history;        // every completed generation
  std::array<std::uint64_t, kStopReasonCount> evaluations_by_stop{};  // this session's evaluations
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

// The figures of a progress reply, from the board and the evaluator's live counters.
struct ProgressFigures {
  std::uint64_t evaluations_done = 0;
  double evaluations_per_second = 0;
  double elapsed_seconds = 0;
  double remaining_seconds = -1;
};
[[nodiscard]] ProgressFigures progress_figures(const ProgressBoard& board, const EvaluatorCounters& counters);

}  // namespace bipedevo
