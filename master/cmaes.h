// CMA-ES (--algorithm cmaes; beyond the paper): the (mu/mu_w, lambda) evolution strategy with
// cumulative step-size adaptation and rank-one plus rank-mu covariance updates, as in Hansen's
// tutorial (2016) and DEAP's cma.Strategy, maximising the fitness; optionally IPOP restarts
// (Auger & Hansen 2005), each with twice the samples, once a search has converged. Samples
// are clipped to the genes' range [-1, 1] to be evaluated; the strategy keeps its unclipped
// samples. The first mean is uniform in [-0.5, 0.5] from the seed, as the DEAP example's.
// Everything depends only on the seed and the configuration; checkpointed after every
// generation and resumed byte for byte.
//
// Output folder: config.json; stats.csv (the GA's columns, over each generation's samples);
// cmaes.csv (generation, evaluations, restart, lambda, sigma, axis_ratio, best_ever);
// generations/NNNN.json (each generation's best sample); checkpoint.json (the strategy alone: a
// resume cuts the tables to its generations); at the end best.json (the best sample of the run).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json_fwd.hpp>

#include "master/algorithm.h"
#include "master/master_config.h"
#include "master/random.h"
#include "master/run_folder.h"
#include "master/run_state.h"

namespace bipedevo {

// CMA-ES's own settings (its flags: cmaes.cpp's CmaesFields).
struct CmaesConfig {
  int lambda = 0;            // samples per generation; 0: 4 + floor(3 ln n), n the genes
  double sigma0 = 0.3;       // the first step size, in genes (which span [-1, 1])
  int evaluations = 30'000;  // the budget: the run ends with the generation that reaches it
  int restarts = 0;          // IPOP: restarts with twice the samples once a search has converged
  double tolfun = 1e-11;     // converged: a generation's and the last 10 bests' range below it (pycma's)
  friend bool operator==(const CmaesConfig&, const CmaesConfig&) = default;
};

// The strategy's state: what a checkpoint holds and a resume restores exactly.
struct CmaesState {
  int generation = 0;          // generations done, over every restart
  std::uint64_t evaluations = 0;
  int restart = 0;             // restarts done
  int generation_in_restart = 0;
  int lambda = 0;
  double sigma = 0;
  Eigen::VectorXd mean, ps, pc;
  Eigen::MatrixXd covariance;
  std::vector<double> recent_bests;  // this restart's last generations' bests (the flat-fitness stop)
  bool converged = false;            // the last search converged and no restart was left
  Random random{1};
  std::uint64_t next_id = 0;
  std::optional<Individual> best;    // of the run
  // An island's under migration (else empty, and not in the checkpoint): the last generation's
  // samples, best first, which its emigrants are drawn from.
  std::vector<Individual> last_generation;
};

// One row of cmaes.csv.
struct CmaesRow {
  int generation = 0;
  std::uint64_t evaluations = 0;
  int restart = 0, lambda = 0;
  double sigma = 0, axis_ratio = 0, best_ever = 0;
};

class CmaesRun final : public Algorithm {
 public:
  CmaesRun(const MasterConfig& config, ProgressBoard& board);

  [[nodiscard]] bool done() const override;
  const Batch& ask() override;
  void tell(const std::vector<EvaluationResult>& results, const Evaluator& evaluator) override;
  void finish() override;
  [[nodiscard]] std::string summary() const override;

  // Migration: a migrant is a sample (its genes), the best N of the island's last generation.
  // Immigrants are injected into the next generation (Hansen 2011, "Injecting external solutions
  // into CMA-ES"): they take the places of its last samples, at most half of them, evaluated as
  // they are, their steps from the mean clipped to a Mahalanobis norm of sqrt(n) + 2n/(n + 2).
  [[nodiscard]] int batches_told() const override { return state_.generation; }
  [[nodiscard]] nlohmann::json emigrants(int n) const override;
  void immigrate(const nlohmann::json& migrants) override;

  [[nodiscard]] const CmaesState& state() const { return state_; }

 private:
  // A fresh search of `lambda` samples from a new random mean (the first, and each restart).
  void start_search(int lambda);
  // The covariance's eigendecomposition (once per generation: sampling, the update's C^-1/2,
  // the stops and the axis ratio all read it).
  void decompose();
  // The strategy's update from the generation's samples, best first.
  void update(const std::vector<std::size_t>& order, const std::vector<Eigen::VectorXd>& steps);
  // Whether the search has converged: flat fitness (the generation's range and the last 10
  // generations' bests within --cmaes-tolfun), no step left, or a degenerate covariance.
  [[nodiscard]] bool converged(double generation_range) const;
  void write_files(const GenerationStats& stats, const CmaesRow& row, const std::vector<Individual>& samples) const;
  void write_genome(const std::filesystem::path& path, const Individual& individual, int generation) const;
  void save() const;
  void load();
  void show(const GenerationStats& stats, const CmaesRow& row, const std::vector<Individual>& samples);

  const MasterConfig& config_;
  const CmaesConfig& settings_;  // config_'s
  ProgressBoard& board_;
  RunFolder folder_;
  std::string fingerprint_;
  int genes_ = 0;
  CmaesState state_;
  Eigen::MatrixXd eigenvectors_;  // of state_.covariance (decompose)
  Eigen::VectorXd eigenvalues_;
  // Between ask() and tell(): the samples (clipped), their unclipped steps, the draws after them.
  struct Asked {
    std::vector<Individual> samples;
    std::vector<Eigen::VectorXd> steps;  // y = B D z of each sample
    Random random{1};
    std::uint64_t next_id = 0;
    Batch batch;
  };
  std::optional<Asked> asked_;
  std::vector<std::vector<double>> immigrants_;  // taken for the next generation
  // The immigrants' places in the asked generation, and their steps.
  void inject(Asked& asked) const;
};

}  // namespace bipedevo
