// One evolutionary run: generation 0 at random, then keep / breed / evaluate, writing the
// output folder and a checkpoint after every generation (with --checkpoint-interval-s S: after
// a session's first generation, then once S seconds have passed since the last, and after the
// run's last; a resume re-computes, to the same bytes, what came after the last checkpoint).
//
// A generation's files are written on a thread of their own while the next generation breeds
// and evaluates (at most one generation in writing: the next waits for it). The progress board
// and the progress line report a generation once its files and checkpoint are on disk.
//
// Output folder: config.json, stats.csv, timing.csv, generations/NNNN.json, best.json,
// checkpoint.json, fitness-cache.bin (README.md, "Output folder").
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>

#include "master/algorithm.h"
#include "master/evaluator.h"
#include "master/fitness_cache.h"
#include "master/master_config.h"
#include "master/progress.h"
#include "master/run_folder.h"
#include "master/run_state.h"
#include "master/writer_thread.h"

namespace bipedevo {

// stats.csv's header and one row (deterministic columns only). The "hopeless" column only with
// the cut-off (`cutoff`), so runs without it write the same file as before it existed.
[[nodiscard]] std::string stats_csv_header(bool cutoff);
[[nodiscard]] std::string stats_csv_row(const GenerationStats& stats, bool cutoff);

class Evolution final : public Algorithm {
 public:
  // Prepares the output folder: a fresh run refuses a folder that already holds a checkpoint;
  // config.resume loads it (and refuses one made under another configuration).
  // Throws std::runtime_error / std::invalid_argument with the reason.
  // `label` begins its progress lines (an island's name).
  // An island's (`label` "island K: ") board is read for its figures only, not its history's
  // diversity, which is then not computed: it is all pairs of up to 400 genomes each generation.
  Evolution(const MasterConfig& config, ProgressBoard& board, std::string label = {});

  // The Algorithm: a generation at a time (ask breeds it, tell takes its results and hands its
  // files to the writer thread, settle waits for them).
  [[nodiscard]] bool done() const override { return state_.generations_done >= config_.ga.generations; }
  const Batch& ask() override;
  void tell(const std::vector<EvaluationResult>& results, const Evaluator& evaluator) override;
  void settle() override { writer_.wait(); }
  void finish() override;
  [[nodiscard]] std::string summary() const override;

  [[nodiscard]] const RunState& state() const { return state_; }

  // Islands: the evaluated genomes from another island that replace the worst of the population
  // the next ask() breeds from.
  void immigrate(std::vector<Individual> immigrants) { immigrants_ = std::move(immigrants); }
  // The configuration the run was made with.
  [[nodiscard]] const MasterConfig& config() const { return config_; }

 private:
  // The genomes of a generation that need evaluating, each distinct genome once.
  struct Plan {
    Batch batch;  // with the settings its genomes are evaluated under
    std::vector<std::vector<std::size_t>> takers;  // takers[k]: indices in the generation that get result k
    int cache_hits = 0;
  };
  // A generation bred and planned, waiting for its evaluations.
  struct Generation {
    int generation = 0;
    std::vector<Individual> next;
    Random random{1};
    std::uint64_t next_id = 0;
    Plan plan;
    std::chrono::steady_clock::time_point bred, started;
    double cpu_started = 0;
  };
  // ask() and tell() in parts: begin_generation() breeds the next generation, the `immigrants`
  // (evaluated, from another island) first replacing the worst of the population it is bred
  // from, and says what to evaluate; end_generation() takes the results (in the batch's task
  // order) and hands the generation's files to the writer thread.
  [[nodiscard]] Generation begin_generation(std::span<const Individual> immigrants) const;
  void end_generation(Generation&& generation, const std::vector<EvaluationResult>& results, const Evaluator& evaluator);
  // What the writer thread needs of a completed generation: copies, so the run can go on.
  struct GenerationFiles {
    GenerationStats stats;
    GenerationTiming timing;
    RunState state;                         // as the checkpoint records it
    std::string cache_entries;              // the fitness cache's entries sealed with it
    std::vector<EvaluationResult> results;  // its evaluations, for the progress board
  };
  // The settings generation `generation` is evaluated under: the run's, with the noise's round
  // under resampled noise. Genome files record these; the cut-off is left out, since it does not
  // change the fitness of a walk it did not cut.
  [[nodiscard]] EvaluationSettings generation_settings(int generation) const;
  // The same with the cut-off's threshold and speed from the generation's survivors (the first
  // `survivors` of `next`, best first), when the cut-off is on and there are survivors.
  [[nodiscard]] EvaluationSettings settings_with_cutoff(const std::vector<Individual>& next, int generation) const;
  Plan plan_evaluations(std::vector<Individual>& next, int generation) const;
  void take_results(const Plan& plan, const std::vector<EvaluationResult>& results, std::vector<Individual>& next);
  // On the writer thread: stats.csv and timing.csv rows, the generation's best, the fitness
  // cache's entries, the checkpoint; then the progress board and the progress line.
  void write_generation(const GenerationFiles& files, const Evaluator& evaluator);
  void show_progress(const GenerationFiles& files, const Evaluator& evaluator);
  void write_best(const std::filesystem::path& path, const Individual& best, int generation) const;
  void rewrite_tables() const;

  const MasterConfig& config_;
  ProgressBoard& board_;
  std::string label_;
  RunFolder folder_;
  RunState state_;
  std::optional<FitnessCache> cache_;  // when config.fitness_cache
  std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
  double wall_before_session_ = 0;
  // When the writer thread last wrote a checkpoint (none yet this session: the epoch).
  std::chrono::steady_clock::time_point last_checkpoint_{};
  WriterThread writer_;  // the generation being written
  std::optional<Generation> asked_;  // between ask() and tell()
  std::vector<Individual> immigrants_;  // for the next ask()
};

}  // namespace bipedevo
