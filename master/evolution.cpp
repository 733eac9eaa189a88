#include "master/evolution.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/sim/urdf_body.h"
#include "common/util/json_file.h"
#include "common/util/logging.h"

namespace bipedevo {
namespace {

std::filesystem::path cache_path(const std::filesystem::path& out) { return out / "fitness-cache.bin"; }

void append_line(const std::filesystem::path& path, const std::string& line) {
  std::ofstream out(path, std::ios::app);
  out << line << '\n';
  if (!out) throw std::runtime_error(path.string() + ": cannot append: " + std::strerror(errno));
}

std::string timing_csv_header() {
  return "generation,evaluations,eval_seconds,wall_seconds,breed_seconds,eval_cpu_seconds";
}
std::string timing_csv_row(const GenerationTiming& t) {
  return fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f}", t.generation, t.evaluations, t.eval_seconds, t.wall_seconds,
                     t.breed_seconds, t.eval_cpu_seconds);
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

namespace {
int stats_stop_columns(bool cutoff) { return cutoff ? kStopReasonCount : static_cast<int>(StopReason::kHopeless); }
// Whether the run cuts hopeless walks (its tables then count them).
bool cuts_walks(const EvaluationSettings& settings) { return settings.model.evaluation_cutoff_factor > 0; }
}  // namespace

std::string stats_csv_header(bool cutoff) {
  std::string header = "generation,best,mean,median,worst,evaluations,cache_hits";
  for (int i = 0; i < stats_stop_columns(cutoff); ++i) header += "," + to_string(static_cast<StopReason>(i));
  return header + ",best_id";
}

std::string stats_csv_row(const GenerationStats& s, bool cutoff) {
  std::string row =
      fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{},{}", s.generation, s.best, s.mean, s.median, s.worst,
                  s.evaluations, s.cache_hits);
  for (int i = 0; i < stats_stop_columns(cutoff); ++i) row += fmt::format(",{}", s.stops[static_cast<std::size_t>(i)]);
  return row + fmt::format(",{}", s.best_id);
}

Evolution::Evolution(const MasterConfig& config, ProgressBoard& board, std::string label)
    : config_(config), board_(board), label_(std::move(label)), folder_(config, {"generations"}) {
  const auto& out = config.out;

  const std::string fingerprint = results_fingerprint(config);
  if (config.resume) {
    state_ = load_checkpoint(checkpoint_path(out));
    if (state_.config_fingerprint != fingerprint) {
      throw std::invalid_argument("cannot resume " + out.string() +
                                  ": its checkpoint was made under another configuration (fingerprint " +
                                  state_.config_fingerprint + ", now " + fingerprint +
                                  "); use the same seed, controller, steps, GA and model settings and body");
    }
    if (state_.generations_done > config.ga.generations) {
      throw std::invalid_argument("cannot resume " + out.string() + ": it has " +
                                  std::to_string(state_.generations_done) + " generations, more than --generations " +
                                  std::to_string(config.ga.generations));
    }
    if (!state_.timing.empty()) wall_before_session_ = state_.timing.back().wall_seconds;
    if (config.fitness_cache) {
      cache_.emplace(cache_path(out), genome_layout(config.evaluation).genes(),
                     FitnessCache::Mark{state_.cache_entries, state_.cache_digest});
    }
    log::get()->info("{}resuming {} after generation {} ({} evaluations so far)", label_, out.string(),
                     state_.generations_done - 1, state_.evaluations_total);
  } else {
    state_.run_id = run_id(config);
    state_.config_fingerprint = fingerprint;
    state_.random = Random(config.ga.seed);
    if (config.fitness_cache) {
      cache_.emplace(cache_path(out), genome_layout(config.evaluation).genes());
      state_.cache_digest = cache_->flush().digest;
    }
  }
  folder_.write_config(config);
  rewrite_tables();

  const std::lock_guard lock(board_.mutex);
  board_.run_id = state_.run_id;
  board_.controller = to_string(config.evaluation.controller);
  board_.out = config.out;
  board_.stop_reasons = stats_stop_columns(cuts_walks(config.evaluation));
  board_.generation = state_.generations_done;
  board_.generations = config.ga.generations;
  board_.evaluations_before_session = state_.evaluations_total;
  for (const GenerationStats& stats : state_.stats) board_.history.push_back({.stats = stats});
  if (!state_.stats.empty()) {
    const GenerationStats& last = state_.stats.back();
    board_.best = last.best;
    board_.mean = last.mean;
    board_.median = last.median;
    if (label_.empty()) {
      const Diversity diversity = population_diversity(state_.population);
      board_.history.back().diversity = diversity.mean_distance;
      board_.history.back().distinct = diversity.distinct;
    }
  }
}

void Evolution::rewrite_tables() const {
  const bool cutoff = cuts_walks(config_.evaluation);
  std::string stats = stats_csv_header(cutoff) + "\n";
  for (const GenerationStats& s : state_.stats) stats += stats_csv_row(s, cutoff) + "\n";
  write_file_atomically(config_.out / "stats.csv", stats);
  std::string timing = timing_csv_header() + "\n";
  for (const GenerationTiming& t : state_.timing) timing += timing_csv_row(t) + "\n";
  write_file_atomically(config_.out / "timing.csv", timing);
}

void Evolution::write_best(const std::filesystem::path& path, const Individual& best, int generation) const {
  GenomeFile file{.controller = config_.evaluation.controller,
                  .genes = best.genes,
                  .fitness = best.fitness(),
                  .origin = fmt::format("{} generation {} genome {} ({})", state_.run_id, generation, best.id, to_string(best.origin)),
                  .settings = generation_settings(generation).model,
                  .evaluation_steps = config_.evaluation.steps,
                  .body = body_reference(config_.evaluation.body.get())};
  write_file_atomically(path, run_genome_text(file, best.id, best.result ? &*best.result : nullptr,
                                              {{"generation", generation}}));
}

void Evolution::write_generation(const GenerationFiles& files, const Evaluator& evaluator) {
  append_line(config_.out / "stats.csv",
              stats_csv_row(files.stats, cuts_walks(config_.evaluation)));
  append_line(config_.out / "timing.csv", timing_csv_row(files.timing));
  const auto best = std::find_if(files.state.population.begin(), files.state.population.end(),
                                 [&](const Individual& i) { return i.id == files.stats.best_id; });
  write_best(config_.out / "generations" / fmt::format("{:04d}.json", files.stats.generation), *best,
             files.stats.generation);
  if (cache_) cache_->append(files.cache_entries);
  // The checkpoint last: a crash before this line leaves the previous one, and resume rewrites
  // the tables (and cuts the fitness cache) from it.
  const auto now = std::chrono::steady_clock::now();
  const bool last = files.state.generations_done >= config_.ga.generations;
  if (config_.checkpoint_interval_s == 0 || last || last_checkpoint_ == std::chrono::steady_clock::time_point{} ||
      std::chrono::duration<double>(now - last_checkpoint_).count() >= config_.checkpoint_interval_s) {
    save_checkpoint(checkpoint_path(config_.out), files.state);
    last_checkpoint_ = now;
  }
  show_progress(files, evaluator);
}

EvaluationSettings Evolution::generation_settings(int generation) const {
  EvaluationSettings settings = config_.evaluation;
  if (settings.model.resampled_evaluation()) settings.model.evaluation_noise_round = generation + 1;
  return settings;
}

EvaluationSettings Evolution::settings_with_cutoff(const std::vector<Individual>& next, int generation) const {
  EvaluationSettings settings = generation_settings(generation);
  const double factor = settings.model.evaluation_cutoff_factor;
  const auto survivors = static_cast<std::size_t>(config_.ga.survivors);
  if (!cuts_walks(settings) || generation == 0 || next.size() < survivors) return settings;
  const double best = next.front().fitness();
  if (best <= 0) return settings;  // no speed to project with
  settings.model.evaluation_cutoff_threshold_ul = next[survivors - 1].fitness();
  settings.model.evaluation_cutoff_speed_ul_per_step = factor * best / settings.steps;
  return settings;
}

Evolution::Plan Evolution::plan_evaluations(std::vector<Individual>& next, int generation) const {
  // Survivors keep their fitness; exact copies of genomes scored earlier in the run take the
  // cached result; twins within the generation share one evaluation. Under resampled noise every
  // genome is evaluated afresh, survivors too, and earlier results are not reused.
  const bool resampled = config_.evaluation.model.resampled_evaluation();
  Plan plan;
  std::vector<EvaluationTask>& tasks = plan.batch.tasks;
  std::map<std::span<const double>, std::size_t, GenesLess> in_batch;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (resampled) next[i].result.reset();
    if (next[i].result) continue;
    const std::span<const double> genes = next[i].genes;
    if (cache_) {
      if (auto cached = resampled ? std::nullopt : cache_->find(genes)) {
        next[i].result = *cached;
        ++plan.cache_hits;
        continue;
      }
      if (auto twin = in_batch.find(genes); twin != in_batch.end()) {
        plan.takers[twin->second].push_back(i);
        ++plan.cache_hits;
        continue;
      }
      in_batch.emplace(genes, tasks.size());
    }
    tasks.push_back({.genome_id = next[i].id, .generation = static_cast<std::uint32_t>(generation), .genes = genes});
    plan.takers.push_back({i});
  }
  return plan;
}

void Evolution::take_results(const Plan& plan, const std::vector<EvaluationResult>& results,
                             std::vector<Individual>& next) {
  for (std::size_t k = 0; k < plan.batch.tasks.size(); ++k) {
    for (std::size_t i : plan.takers[k]) next[i].result = results[k];
    if (cache_ && !config_.evaluation.model.resampled_evaluation()) cache_->insert(plan.batch.tasks[k].genes, results[k]);
  }
}

void Evolution::show_progress(const GenerationFiles& files, const Evaluator& evaluator) {
  const GenerationStats& stats = files.stats;
  const Diversity diversity = label_.empty() ? population_diversity(files.state.population) : Diversity{};
  const EvaluatorCounters counters = evaluator.counters();
  ProgressFigures figures;
  {
    const std::lock_guard lock(board_.mutex);
    board_.best = stats.best;
    board_.mean = stats.mean;
    board_.median = stats.median;
    for (const Individual& individual : files.state.population) {
      if (individual.id == stats.best_id) board_.best_genes = individual.genes;
    }
    ++board_.generations_this_session;
    board_.history.push_back({.stats = stats, .diversity = diversity.mean_distance, .distinct = diversity.distinct});
    for (const EvaluationResult& result : files.results) {
      ++board_.evaluations_by_stop[static_cast<std::size_t>(result.stop)];
    }
    figures = progress_figures(board_, counters);
  }
  log::get()->info("{}generation {}/{}  best {:.3f}  mean {:.3f}  median {:.3f}  |  {} evals ({} cached)  {:.1f} evals/s  "
                   "{} workers  ETA {:.0f} s",
                   label_, stats.generation + 1, config_.ga.generations, stats.best, stats.mean, stats.median,
                   figures.evaluations_done, stats.cache_hits, figures.evaluations_per_second,
                   counters.workers_connected, figures.remaining_seconds);
}

const Batch& Evolution::ask() {
  asked_ = begin_generation(immigrants_);
  immigrants_.clear();
  return asked_->plan.batch;
}

void Evolution::tell(const std::vector<EvaluationResult>& results, const Evaluator& evaluator) {
  end_generation(std::move(*asked_), results, evaluator);
  asked_.reset();
}

std::string Evolution::summary() const {
  return fmt::format("run finished: best fitness {:.3f} after {} generations; results in {}", state_.stats.back().best,
                     config_.ga.generations, config_.out.string());
}

void Evolution::finish() {
  writer_.wait();
  {
    const std::lock_guard lock(board_.mutex);
    board_.state = RunPhase::kFinished;
    board_.generation = config_.ga.generations;
  }
  const auto best = std::max_element(state_.population.begin(), state_.population.end(),
                                     [](const Individual& a, const Individual& b) { return a.fitness() < b.fitness(); });
  write_best(config_.out / "best.json", *best, state_.generations_done - 1);
}

Evolution::Generation Evolution::begin_generation(std::span<const Individual> immigrants) const {
  const int genome_length = genome_layout(config_.evaluation).genes();
  Generation g{.generation = state_.generations_done, .random = state_.random, .next_id = state_.next_id};
  {
    const std::lock_guard lock(board_.mutex);
    board_.generation = g.generation;
    board_.state = RunPhase::kEvaluating;
  }
  g.bred = std::chrono::steady_clock::now();
  // Breed on copies: an interrupted generation leaves the state as the checkpoint has it.
  if (immigrants.empty()) {
    g.next = next_generation(state_.population, g.generation, config_.ga, genome_length, g.random, g.next_id,
                             config_.initial_genes);
  } else {
    std::vector<Individual> population = state_.population;
    sort_by_fitness(population);
    population.resize(population.size() - std::min(population.size(), immigrants.size()));
    for (const Individual& immigrant : immigrants) {
      population.push_back(immigrant);
      population.back().id = g.next_id++;
      population.back().origin = Origin::kMigrant;
    }
    g.next = next_generation(population, g.generation, config_.ga, genome_length, g.random, g.next_id,
                             config_.initial_genes);
  }
  g.plan = plan_evaluations(g.next, g.generation);
  g.plan.batch.settings = settings_with_cutoff(g.next, g.generation);
  g.started = std::chrono::steady_clock::now();
  g.cpu_started = process_cpu_seconds() - writer_.cpu_seconds();
  return g;
}

void Evolution::end_generation(Generation&& g, const std::vector<EvaluationResult>& results,
                               const Evaluator& evaluator) {
  const double eval_cpu_seconds = process_cpu_seconds() - writer_.cpu_seconds() - g.cpu_started;
  const double eval_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - g.started).count();
  take_results(g.plan, results, g.next);

  const int generation = g.generation;
  state_.population = std::move(g.next);
  state_.random = g.random;
  state_.next_id = g.next_id;
  state_.generations_done = generation + 1;
  state_.evaluations_total += g.plan.batch.tasks.size();
  const int evaluations = static_cast<int>(g.plan.batch.tasks.size());
  const GenerationStats stats = compute_stats(generation, state_.population, evaluations, g.plan.cache_hits);
  const double wall = wall_before_session_ +
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start_).count();
  const GenerationTiming timing{.generation = generation, .evaluations = evaluations,
                                .eval_seconds = eval_seconds, .wall_seconds = wall,
                                .breed_seconds = std::chrono::duration<double>(g.started - g.bred).count(),
                                .eval_cpu_seconds = eval_cpu_seconds};
  state_.stats.push_back(stats);
  state_.timing.push_back(timing);
  GenerationFiles files{.stats = stats, .timing = timing, .results = results};
  if (cache_) {
    FitnessCache::Sealed sealed = cache_->seal();
    state_.cache_entries = sealed.mark.entries;
    state_.cache_digest = sealed.mark.digest;
    files.cache_entries = std::move(sealed.entries);
  }
  files.state = state_;
  // After the previous generation's files (run waits for them).
  writer_.run([this, files = std::move(files), &evaluator] { write_generation(files, evaluator); });
}

}  // namespace bipedevo
