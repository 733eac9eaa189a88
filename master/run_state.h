// What a run has done so far: the evaluated population, the random engine, the statistics of
// every generation. Saved after every generation as the checkpoint, from which --resume goes on
// exactly as if the run had never stopped.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/sim/evaluation.h"
#include "master/ga.h"
#include "master/random.h"

namespace bipedevo {

// One row of stats.csv: deterministic (same seed and configuration, same row).
struct GenerationStats {
  int generation = 0;
  double best = 0, mean = 0, median = 0, worst = 0;
  int evaluations = 0;  // genomes evaluated in this generation (survivors are not re-evaluated)
  int cache_hits = 0;   // new genomes answered by the fitness cache instead (exact copies)
  std::array<int, kStopReasonCount> stops{};  // stop reasons across the whole population
  std::uint64_t best_id = 0;
};

// One row of timing.csv: wall-clock figures, which differ from run to run.
struct GenerationTiming {
  int generation = 0;
  int evaluations = 0;
  double eval_seconds = 0;   // wall time the evaluator took
  double wall_seconds = 0;   // since the run (or its first start) began
  double breed_seconds = 0;  // selection, variation and cache look-ups before evaluating
  double eval_cpu_seconds = 0;  // CPU time of the master process while the evaluator ran, but for
                                // the thread writing the previous generation's files
  // (The rest of a generation's wall_seconds step is statistics, handing the generation to the
  // thread that writes its files, and waiting for the previous generation's when they take longer
  // than an evaluation.)
};

struct RunState {
  std::string run_id;
  std::string config_fingerprint;  // of everything that shapes results; resume refuses a mismatch
  int generations_done = 0;        // generations [0, generations_done) are complete
  Random random{1};
  std::uint64_t next_id = 0;
  std::vector<Individual> population;  // evaluated, in the order bred (survivors, then children)
  std::vector<GenerationStats> stats;
  std::vector<GenerationTiming> timing;
  std::uint64_t evaluations_total = 0;
  // Complete entries of fitness-cache.bin and their digest (master/fitness_cache.h).
  std::uint64_t cache_entries = 0;
  std::uint64_t cache_digest = 0;
};

[[nodiscard]] GenerationStats compute_stats(int generation, const std::vector<Individual>& population, int evaluations,
                                            int cache_hits);

// The checkpoint's JSON (nlohmann's conventions; a missing field throws).
void to_json(nlohmann::json& j, const GenerationStats& stats);
void from_json(const nlohmann::json& j, GenerationStats& stats);
void to_json(nlohmann::json& j, const GenerationTiming& timing);
void from_json(const nlohmann::json& j, GenerationTiming& timing);
void to_json(nlohmann::json& j, const Individual& individual);
void from_json(const nlohmann::json& j, Individual& individual);
void to_json(nlohmann::json& j, const RunState& state);
void from_json(const nlohmann::json& j, RunState& state);

// A run folder's checkpoint file.
[[nodiscard]] inline std::filesystem::path checkpoint_path(const std::filesystem::path& out) {
  return out / "checkpoint.json";
}

// A genome of a run's output (best.json, generations/NNNN.json, elites/CCCCCC.json) as text: its
// genome file and what its evaluation was (the genome's id in the run, the steps walked, the stop;
// 0 and "" for a genome never evaluated), with the fields of the object `extra` beside them.
[[nodiscard]] std::string run_genome_text(const GenomeFile& file, std::uint64_t genome_id,
                                          const EvaluationResult* result, const nlohmann::json& extra);

// Checkpoint file: JSON with a checksum over its content. save is atomic (write, fsync, rename).
void save_checkpoint(const std::filesystem::path& path, const RunState& state);
// Throws std::runtime_error naming the path and the problem: missing, truncated, corrupt
// (checksum mismatch), or inconsistent.
RunState load_checkpoint(const std::filesystem::path& path);

// --initial-population: the evaluated population of another run's checkpoint (PATH, or
// PATH/checkpoint.json for a run folder), best first, or the one genome of a genome file (PATH
// holding "genes", e.g. a best.json), as genomes for `controller`. Throws std::invalid_argument
// naming the path and the problem: neither a checkpoint nor a genome file, a genome that is not
// the controller's (on a body with `pairs` pairs of legs), more genomes than `population`.
std::vector<std::vector<double>> load_initial_population(const std::filesystem::path& path, Controller controller,
                                                         const GenomeLayout& layout, int population);

}  // namespace bipedevo
