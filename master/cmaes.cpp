#include "master/cmaes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/sim/urdf_body.h"
#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "master/evolution.h"
#include "master/island_pool.h"

namespace bipedevo {
namespace {

// The strategy's constants for n genes and lambda samples (Hansen 2016, Table 1).
struct Constants {
  int mu = 0;
  Eigen::VectorXd weights;
  double mueff = 0, cc = 0, cs = 0, c1 = 0, cmu = 0, damps = 0, chi_n = 0;
  Constants(int n, int lambda) : mu(lambda / 2), weights(mu) {
    for (int i = 0; i < mu; ++i) weights[i] = std::log(mu + 0.5) - std::log(i + 1.0);
    weights /= weights.sum();
    mueff = 1.0 / weights.squaredNorm();
    const double dn = n;
    cc = (4 + mueff / dn) / (dn + 4 + 2 * mueff / dn);
    cs = (mueff + 2) / (dn + mueff + 5);
    c1 = 2 / ((dn + 1.3) * (dn + 1.3) + mueff);
    cmu = std::min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((dn + 2) * (dn + 2) + mueff));
    damps = 1 + 2 * std::max(0.0, std::sqrt((mueff - 1) / (dn + 1)) - 1) + cs;
    chi_n = std::sqrt(dn) * (1 - 1 / (4 * dn) + 1 / (21 * dn * dn));
  }
};

int default_lambda(int n) { return 4 + static_cast<int>(std::floor(3 * std::log(static_cast<double>(n)))); }

// Generations whose bests must lie within --cmaes-tolfun (pycma's tolfun: 10).
constexpr std::size_t kFlatGenerations = 10;
constexpr double kTolX = 1e-12;         // step in every coordinate, relative to sigma0
constexpr double kMaxCondition = 1e14;  // of the covariance

std::string cmaes_csv_header() { return "generation,evaluations,restart,lambda,sigma,axis_ratio,best_ever"; }
std::string cmaes_csv_row(const CmaesRow& r) {
  return fmt::format("{},{},{},{},{:.9g},{:.9g},{:.9g}", r.generation, r.evaluations, r.restart, r.lambda, r.sigma,
                     r.axis_ratio, r.best_ever);
}

nlohmann::json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Eigen::VectorXd vector_from(const nlohmann::json& j, int n) {
  const auto values = j.get<std::vector<double>>();
  if (static_cast<int>(values.size()) != n) throw std::invalid_argument("a vector of " + std::to_string(n) + " expected");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), n);
}

// The header and first `rows` rows of a table the run appends to, rewritten without the row of a
// generation whose checkpoint was never saved. Throws naming the file when it has fewer rows.
std::vector<std::string> keep_rows(const std::filesystem::path& path, int rows) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.size() < static_cast<std::size_t>(rows) + 1) {
    throw std::runtime_error(path.string() + " has " + std::to_string(lines.empty() ? 0 : lines.size() - 1) +
                             " rows, fewer than the checkpoint's " + std::to_string(rows) + " generations");
  }
  lines.resize(static_cast<std::size_t>(rows) + 1);
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  write_file_atomically(path, text);
  return lines;
}

// A row of stats.csv as the progress board's history holds it (generation to evaluations).
GenerationStats stats_from_row(const std::string& row) {
  std::vector<std::string> fields;
  std::istringstream in(row);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (fields.size() < 6) throw std::runtime_error("stats.csv: a row of " + std::to_string(fields.size()) + " fields");
  return {.generation = std::stoi(fields[0]), .best = std::stod(fields[1]), .mean = std::stod(fields[2]),
          .median = std::stod(fields[3]), .worst = std::stod(fields[4]), .evaluations = std::stoi(fields[5])};
}

}  // namespace

CmaesRun::CmaesRun(const MasterConfig& config, ProgressBoard& board)
    : config_(config),
      settings_(config.searches.of<CmaesConfig>("cmaes")),
      board_(board),
      folder_(config, {"generations"}),
      fingerprint_(results_fingerprint(config)),
      genes_(genome_layout(config.evaluation).genes()) {
  state_.random = Random(config.ga.seed);
  if (config.resume) {
    load();
    decompose();
  } else {
    start_search(settings_.lambda > 0 ? settings_.lambda : default_lambda(genes_));
  }
  folder_.write_config(config);
  std::vector<std::string> history;
  if (config.resume) {
    history = keep_rows(config.out / "stats.csv", state_.generation);
    keep_rows(config.out / "cmaes.csv", state_.generation);
    history.erase(history.begin());
  } else {
    write_file_atomically(config.out / "stats.csv", stats_csv_header(false) + "\n");
    write_file_atomically(config.out / "cmaes.csv", cmaes_csv_header() + "\n");
  }
  const std::lock_guard lock(board_.mutex);
  board_.run_id = run_id(config);
  board_.controller = to_string(config.evaluation.controller);
  board_.out = config.out;
  board_.stop_reasons = static_cast<int>(StopReason::kHopeless);
  board_.generation = state_.generation;
  board_.generations = state_.generation + static_cast<int>((settings_.evaluations - std::min<std::uint64_t>(
                                                                state_.evaluations, settings_.evaluations) +
                                                            state_.lambda - 1) / state_.lambda);
  board_.evaluations_before_session = state_.evaluations;
  for (const std::string& row : history) board_.history.push_back({.stats = stats_from_row(row)});
  if (state_.best) board_.best = state_.best->fitness();
}

void CmaesRun::start_search(int lambda) {
  state_.lambda = lambda;
  state_.generation_in_restart = 0;
  state_.sigma = settings_.sigma0;
  state_.mean.resize(genes_);
  for (int i = 0; i < genes_; ++i) state_.mean[i] = state_.random.uniform01() - 0.5;
  state_.ps = Eigen::VectorXd::Zero(genes_);
  state_.pc = Eigen::VectorXd::Zero(genes_);
  state_.covariance = Eigen::MatrixXd::Identity(genes_, genes_);
  state_.recent_bests.clear();
  decompose();
}

void CmaesRun::decompose() {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(state_.covariance);
  eigenvectors_ = eigen.eigenvectors();
  eigenvalues_ = eigen.eigenvalues();
}

bool CmaesRun::done() const {
  return state_.converged || state_.evaluations >= static_cast<std::uint64_t>(settings_.evaluations);
}

const Batch& CmaesRun::ask() {
  {
    const std::lock_guard lock(board_.mutex);
    board_.generation = state_.generation;
    board_.state = RunPhase::kEvaluating;
  }
  Asked& asked = asked_.emplace(Asked{.random = state_.random, .next_id = state_.next_id});
  const Eigen::MatrixXd bd = eigenvectors_ * eigenvalues_.cwiseMax(0.0).cwiseSqrt().asDiagonal();
  Eigen::VectorXd z(genes_);
  for (int k = 0; k < state_.lambda; ++k) {
    for (int i = 0; i < genes_; ++i) z[i] = asked.random.normal();
    const Eigen::VectorXd y = bd * z;
    const Eigen::VectorXd x = (state_.mean + state_.sigma * y).cwiseMax(-1.0).cwiseMin(1.0);
    asked.steps.push_back(y);
    asked.samples.push_back({.id = asked.next_id++, .genes = std::vector<double>(x.data(), x.data() + genes_),
                             .origin = Origin::kSampled});
  }
  inject(asked);
  for (const Individual& sample : asked.samples) {
    asked.batch.tasks.push_back({.genome_id = sample.id, .generation = static_cast<std::uint32_t>(state_.generation),
                                 .genes = sample.genes});
  }
  asked.batch.settings = config_.evaluation;
  if (asked.batch.settings.model.resampled_evaluation()) {
    asked.batch.settings.model.evaluation_noise_round = state_.generation + 1;
  }
  return asked.batch;
}

void CmaesRun::inject(Asked& asked) const {
  const std::size_t count = std::min(immigrants_.size(), static_cast<std::size_t>(state_.lambda / 2));
  const double n = genes_;
  const double limit = std::sqrt(n) + 2 * n / (n + 2);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t place = asked.samples.size() - count + i;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(immigrants_[i].data(), genes_).cwiseMax(-1.0).cwiseMin(1.0);
    Eigen::VectorXd y = (x - state_.mean) / state_.sigma;
    // ||C^-1/2 y||: C^-1/2 y = B D^-1 B^T y, whose norm is that of D^-1 B^T y.
    const double norm = (eigenvalues_.cwiseMax(1e-300).cwiseSqrt().cwiseInverse().asDiagonal() *
                         (eigenvectors_.transpose() * y)).norm();
    if (norm > limit) y *= limit / norm;
    asked.steps[place] = y;
    asked.samples[place].genes = std::vector<double>(x.data(), x.data() + genes_);
    asked.samples[place].origin = Origin::kMigrant;
  }
}

nlohmann::json CmaesRun::emigrants(int n) const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < state_.last_generation.size() && i < static_cast<std::size_t>(n); ++i) {
    out.push_back(state_.last_generation[i]);
  }
  return out;
}

void CmaesRun::immigrate(const nlohmann::json& migrants) {
  immigrants_.clear();
  for (const nlohmann::json& m : migrants) {
    auto genes = m.at("genes").get<std::vector<double>>();
    if (std::ssize(genes) != genes_) {
      throw std::invalid_argument("a migrant has " + std::to_string(genes.size()) + " genes, not " +
                                  std::to_string(genes_));
    }
    immigrants_.push_back(std::move(genes));
  }
}

void CmaesRun::update(const std::vector<std::size_t>& order, const std::vector<Eigen::VectorXd>& steps) {
  const Constants k(genes_, state_.lambda);
  Eigen::VectorXd yw = Eigen::VectorXd::Zero(genes_);
  for (int i = 0; i < k.mu; ++i) yw += k.weights[i] * steps[order[static_cast<std::size_t>(i)]];
  state_.mean += state_.sigma * yw;
  const Eigen::MatrixXd inverse_sqrt = eigenvectors_ *
                                       eigenvalues_.cwiseMax(1e-300).cwiseSqrt().cwiseInverse().asDiagonal() *
                                       eigenvectors_.transpose();
  state_.ps = (1 - k.cs) * state_.ps + std::sqrt(k.cs * (2 - k.cs) * k.mueff) * (inverse_sqrt * yw);
  const int g = state_.generation_in_restart + 1;
  const bool hsig = state_.ps.norm() / std::sqrt(1 - std::pow(1 - k.cs, 2.0 * g)) / k.chi_n < 1.4 + 2.0 / (genes_ + 1);
  state_.pc = (1 - k.cc) * state_.pc + (hsig ? std::sqrt(k.cc * (2 - k.cc) * k.mueff) : 0.0) * yw;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(genes_, genes_);
  for (int i = 0; i < k.mu; ++i) {
    const Eigen::VectorXd& y = steps[order[static_cast<std::size_t>(i)]];
    rank_mu += k.weights[i] * y * y.transpose();
  }
  const double keep = 1 - k.c1 - k.cmu + (hsig ? 0.0 : k.c1 * k.cc * (2 - k.cc));
  state_.covariance = keep * state_.covariance + k.c1 * state_.pc * state_.pc.transpose() + k.cmu * rank_mu;
  state_.covariance = 0.5 * (state_.covariance + state_.covariance.transpose()).eval();
  state_.sigma *= std::exp((k.cs / k.damps) * (state_.ps.norm() / k.chi_n - 1));
  decompose();
}

bool CmaesRun::converged(double generation_range) const {
  const auto& bests = state_.recent_bests;
  if (bests.size() >= kFlatGenerations && generation_range < settings_.tolfun) {
    const auto [low, high] = std::minmax_element(bests.begin(), bests.end());
    if (*high - *low < settings_.tolfun) return true;
  }
  const double largest_step =
      state_.sigma * std::max(state_.covariance.diagonal().cwiseSqrt().maxCoeff(), state_.pc.cwiseAbs().maxCoeff());
  if (largest_step < kTolX * settings_.sigma0) return true;
  return eigenvalues_.minCoeff() <= 0 || eigenvalues_.maxCoeff() / eigenvalues_.minCoeff() > kMaxCondition;
}

void CmaesRun::tell(const std::vector<EvaluationResult>& results, const Evaluator&) {
  Asked& asked = *asked_;
  for (std::size_t i = 0; i < results.size(); ++i) asked.samples[i].result = results[i];
  std::vector<std::size_t> order(asked.samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return asked.samples[a].fitness() > asked.samples[b].fitness();
  });
  const Individual& best = asked.samples[order.front()];
  if (!state_.best || best.fitness() > state_.best->fitness()) state_.best = best;
  update(order, asked.steps);
  immigrants_.clear();
  if (!config_.island_of.empty()) {
    state_.last_generation.clear();
    for (const std::size_t i : order) state_.last_generation.push_back(asked.samples[i]);
  }
  state_.random = asked.random;
  state_.next_id = asked.next_id;
  state_.evaluations += asked.samples.size();
  state_.recent_bests.push_back(best.fitness());
  if (state_.recent_bests.size() > kFlatGenerations) state_.recent_bests.erase(state_.recent_bests.begin());
  const GenerationStats stats =
      compute_stats(state_.generation, asked.samples, static_cast<int>(asked.samples.size()), 0);
  const CmaesRow row{.generation = state_.generation, .evaluations = state_.evaluations, .restart = state_.restart,
                     .lambda = state_.lambda, .sigma = state_.sigma,
                     .axis_ratio = std::sqrt(eigenvalues_.maxCoeff() / std::max(eigenvalues_.minCoeff(), 1e-300)),
                     .best_ever = state_.best->fitness()};
  ++state_.generation;
  ++state_.generation_in_restart;
  if (converged(stats.best - stats.worst) && !done()) {
    if (state_.restart < settings_.restarts) {
      ++state_.restart;
      log::get()->info("CMA-ES converged after {} generations of this search; restart {} with {} samples",
                       state_.generation_in_restart, state_.restart, 2 * state_.lambda);
      start_search(2 * state_.lambda);
    } else {
      state_.converged = true;
      log::get()->info("CMA-ES converged after {} evaluations, no restart left (--cmaes-restarts {})",
                       state_.evaluations, settings_.restarts);
    }
  }
  write_files(stats, row, asked.samples);
  show(stats, row, asked.samples);
  asked_.reset();
}

void CmaesRun::write_genome(const std::filesystem::path& path, const Individual& individual, int generation) const {
  GenomeFile file{.controller = config_.evaluation.controller,
                  .genes = individual.genes,
                  .fitness = individual.fitness(),
                  .origin = fmt::format("{} cmaes generation {} genome {}", run_id(config_), generation, individual.id),
                  .settings = config_.evaluation.model,
                  .evaluation_steps = config_.evaluation.steps,
                  .body = body_reference(config_.evaluation.body.get())};
  write_file_atomically(path, run_genome_text(file, individual.id, individual.result ? &*individual.result : nullptr,
                                              {{"generation", generation}}));
}

void CmaesRun::write_files(const GenerationStats& stats, const CmaesRow& row,
                           const std::vector<Individual>& samples) const {
  std::ofstream(config_.out / "stats.csv", std::ios::app) << stats_csv_row(stats, false) << "\n";
  std::ofstream(config_.out / "cmaes.csv", std::ios::app) << cmaes_csv_row(row) << "\n";
  const auto best = std::find_if(samples.begin(), samples.end(), [&](const Individual& i) { return i.id == stats.best_id; });
  write_genome(config_.out / "generations" / fmt::format("{:04d}.json", stats.generation), *best, stats.generation);
  save();  // last: a crash before it leaves the previous generation's, and resume cuts the tables to it
}

void CmaesRun::save() const {
  const Eigen::MatrixXd& c = state_.covariance;
  nlohmann::json state = {
      {"fingerprint", fingerprint_},  {"generation", state_.generation},
      {"evaluations", state_.evaluations}, {"restart", state_.restart},
      {"generation_in_restart", state_.generation_in_restart}, {"lambda", state_.lambda},
      {"sigma", state_.sigma},        {"mean", vector_json(state_.mean)},
      {"ps", vector_json(state_.ps)}, {"pc", vector_json(state_.pc)},
      {"covariance", std::vector<double>(c.data(), c.data() + c.size())},
      {"recent_bests", state_.recent_bests}, {"converged", state_.converged},
      {"random", state_.random.state()}, {"next_id", state_.next_id}};
  if (state_.best) state["best"] = *state_.best;
  if (!state_.last_generation.empty()) state["last_generation"] = state_.last_generation;
  save_sealed_checkpoint(checkpoint_path(config_.out), state);
}

void CmaesRun::load() {
  const auto path = checkpoint_path(config_.out);
  const nlohmann::json j = load_sealed_checkpoint(path, fingerprint_);
  try {
    CmaesState& s = state_;
    s.generation = j.at("generation").get<int>();
    s.evaluations = j.at("evaluations").get<std::uint64_t>();
    s.restart = j.at("restart").get<int>();
    s.generation_in_restart = j.at("generation_in_restart").get<int>();
    s.lambda = j.at("lambda").get<int>();
    s.sigma = j.at("sigma").get<double>();
    s.mean = vector_from(j.at("mean"), genes_);
    s.ps = vector_from(j.at("ps"), genes_);
    s.pc = vector_from(j.at("pc"), genes_);
    s.covariance = vector_from(j.at("covariance"), genes_ * genes_).reshaped(genes_, genes_);
    s.recent_bests = j.at("recent_bests").get<std::vector<double>>();
    s.converged = j.at("converged").get<bool>();
    s.random = Random::from_state(j.at("random").get<std::string>());
    s.next_id = j.at("next_id").get<std::uint64_t>();
    if (j.contains("best")) s.best = j.at("best").get<Individual>();
    if (j.contains("last_generation")) s.last_generation = j.at("last_generation").get<std::vector<Individual>>();
  } catch (const std::exception& error) {
    throw std::runtime_error(path.string() + ": " + error.what());
  }
  log::get()->info("resuming {} after generation {} ({} evaluations so far)", config_.out.string(),
                   state_.generation - 1, state_.evaluations);
}

void CmaesRun::show(const GenerationStats& stats, const CmaesRow& row, const std::vector<Individual>& samples) {
  {
    const std::lock_guard lock(board_.mutex);
    board_.best = row.best_ever;
    board_.mean = stats.mean;
    board_.median = stats.median;
    board_.best_genes = state_.best->genes;
    ++board_.generations_this_session;
    board_.history.push_back({.stats = stats});
    for (const Individual& sample : samples) ++board_.evaluations_by_stop[static_cast<std::size_t>(sample.result->stop)];
  }
  log::get()->info("generation {}  best {:.3f} (ever {:.3f})  mean {:.3f}  sigma {:.4f}  axis ratio {:.1f}  |  {}/{} evals",
                   row.generation, stats.best, row.best_ever, stats.mean, row.sigma, row.axis_ratio, row.evaluations,
                   settings_.evaluations);
}

void CmaesRun::finish() {
  if (state_.best) write_genome(config_.out / "best.json", *state_.best, state_.generation - 1);
  const std::lock_guard lock(board_.mutex);
  board_.state = RunPhase::kFinished;
  board_.generation = state_.generation;
  board_.generations = state_.generation;
}

std::string CmaesRun::summary() const {
  return fmt::format("run finished: best fitness {:.3f} after {} generations ({} evaluations, {} restarts); results in {}",
                     state_.best ? state_.best->fitness() : 0.0, state_.generation, state_.evaluations, state_.restart,
                     config_.out.string());
}

namespace {

struct CmaesFields {
  template <typename Config, typename Visitor>
  static void visit(Config& c, Visitor&& visit) {
    visit("cmaes_lambda", c.lambda, "with cmaes: samples per generation; 0: 4 + floor(3 ln n), n the genes",
          Range{0, 1'000'000});
    visit("cmaes_sigma0", c.sigma0, "with cmaes: the first step size, in genes", Range{1e-6, 2.0});
    visit("cmaes_evaluations", c.evaluations, "with cmaes: the budget; the run ends with the generation that reaches it",
          Range{1, 1'000'000'000});
    visit("cmaes_restarts", c.restarts,
          "with cmaes: IPOP restarts, each with twice the samples, once a search has converged", Range{0, 20});
    visit("cmaes_tolfun", c.tolfun,
          "with cmaes: converged when a generation's fitness range and its last 10 bests' range are below this",
          Range{0.0, 1e9});
  }
};

}  // namespace

AlgorithmKind cmaes_kind() {
  auto check = [](const MasterConfig& c) {
    auto refuse = [](const std::string& what) {
      throw std::invalid_argument("--algorithm cmaes cannot be used with " + what);
    };
    if (c.searches.of<CmaesConfig>("cmaes").lambda == 1) throw std::invalid_argument("--cmaes-lambda must be 0 (the default) or at least 2, got 1");
    if (!c.initial_population.empty()) refuse("--initial-population (its first mean is random)");
    if (c.evaluation.model.evaluation_cutoff_factor > 0) refuse("--evaluation-cutoff-factor (it needs the GA's survivors)");
    if (c.checkpoint_interval_s > 0) refuse("--checkpoint-interval-s (it checkpoints after every generation)");
  };
  auto make = [](const MasterConfig& c, ProgressBoard& board) -> std::unique_ptr<Run> {
    if (c.islands.count > 1) return std::make_unique<IslandPool>(c, board);
    return std::make_unique<CmaesRun>(c, board);
  };
  return {.name = "cmaes",
          .help = "CMA-ES, Hansen 2016, optionally with IPOP restarts",
          .settings = [] { return std::make_unique<SettingsOf<CmaesConfig, CmaesFields>>(); },
          .group = "CMA-ES",
          .section = "cmaes",
          .budget = "cmaes_evaluations",
          .migrates = true,
          .check = check,
          .make = make};
}

}  // namespace bipedevo
