#include "master/map_elites.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/sim/urdf_body.h"
#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "master/island_pool.h"

namespace bipedevo {
namespace {


nlohmann::json shape_json(const ArchiveShape& shape) {
  nlohmann::json j = {{"cells", shape.cells}, {"descriptors", nlohmann::json::array()}};
  for (std::size_t i = 0; i < shape.descriptors.size(); ++i) {
    j["descriptors"].push_back(
        {{"name", to_string(shape.descriptors[i])}, {"min", shape.ranges[i].first}, {"max", shape.ranges[i].second}});
  }
  return j;
}

nlohmann::json row_json(const BatchStats& s) {
  return {{"batch", s.batch},       {"evaluations", s.evaluations}, {"elites", s.elites}, {"coverage", s.coverage},
          {"qd_score", s.qd_score}, {"best", s.best},               {"best_cell", s.best_cell},
          {"inserted", s.inserted}};
}

BatchStats row_from_json(const nlohmann::json& j) {
  return {.batch = j.at("batch").get<int>(), .evaluations = j.at("evaluations").get<std::uint64_t>(),
          .elites = j.at("elites").get<std::size_t>(), .coverage = j.at("coverage").get<double>(),
          .qd_score = j.at("qd_score").get<double>(), .best = j.at("best").get<double>(),
          .best_cell = j.at("best_cell").get<std::size_t>(), .inserted = j.at("inserted").get<int>()};
}

}  // namespace

std::string qd_csv_header() { return "batch,evaluations,elites,coverage,qd_score,best,best_cell,inserted"; }

std::string qd_csv_row(const BatchStats& s) {
  return fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{},{}", s.batch, s.evaluations, s.elites, s.coverage, s.qd_score,
                     s.best, s.best_cell, s.inserted);
}

MapElitesRun::MapElitesRun(const MasterConfig& config, ProgressBoard& board)
    : config_(config),
      settings_(config.searches.of<MapElitesConfig>("map-elites")),
      board_(board),
      folder_(config, {}),
      fingerprint_(results_fingerprint(config)),
      archive_(archive_shape(settings_)),
      random_(config.ga.seed) {
  const std::filesystem::path& out = config.out;
  if (config.resume) {
    const nlohmann::json state =
        load_sealed_checkpoint(checkpoint_path(out), fingerprint_, "configuration or archive shape");
    try {
      batches_done_ = state.at("batches_done").get<int>();
      if (batches_done_ > total_batches()) {
        throw std::invalid_argument("cannot resume " + out.string() + ": it has " + std::to_string(batches_done_) +
                                    " batches, more than 1 + --map-batches " + std::to_string(settings_.batches));
      }
      random_ = Random::from_state(state.at("random").get<std::string>());
      next_id_ = state.at("next_id").get<std::uint64_t>();
      for (const nlohmann::json& row : state.at("rows")) rows_.push_back(row_from_json(row));
      archive_ = GridArchive::from_json(archive_.shape(), state.at("archive"));
    } catch (const nlohmann::json::exception& error) {
      throw std::runtime_error(checkpoint_path(out).string() + ": " + error.what());
    }
    log::get()->info("resuming {} after batch {} ({} elites)", out.string(), batches_done_ - 1, archive_.elites().size());
  }
  folder_.write_config(config);
  std::string table = qd_csv_header() + "\n";
  for (const BatchStats& row : rows_) table += qd_csv_row(row) + "\n";
  write_file_atomically(out / "qd.csv", table);
  const std::lock_guard lock(board_.mutex);
  board_.run_id = run_id(config);
  board_.controller = to_string(config.evaluation.controller);
  board_.generations = total_batches();
  board_.generation = batches_done_;
  board_.out = out;
  for (const BatchStats& row : rows_) {  // what the checkpoint keeps of the batches before this session
    board_.history.push_back(GenerationRow{.stats = {.generation = row.batch, .best = row.best, .mean = std::nan(""),
                                                     .median = std::nan(""), .worst = std::nan(""),
                                                     .evaluations = static_cast<int>(row.evaluations - board_.evaluations_before_session)}});
    board_.evaluations_before_session = row.evaluations;
  }
}

EvaluationSettings MapElitesRun::batch_settings(int batch) const {
  EvaluationSettings settings = config_.evaluation;
  if (settings.model.resampled_evaluation()) settings.model.evaluation_noise_round = batch + 1;
  settings.descriptors = true;
  return settings;
}

std::vector<Elite> MapElitesRun::breed(int batch, Random& random, std::uint64_t& next_id) const {
  const int length = genome_layout(config_.evaluation).genes();
  std::vector<Elite> genomes;
  // The first batch, and any batch while the archive is empty (no walk defined the descriptors):
  // random genomes.
  if (batch == 0 || archive_.elites().empty()) {
    const int count = batch == 0 ? settings_.initial_batch : settings_.batch_size;
    for (int k = 0; k < count; ++k) {
      Elite e{.id = next_id++, .genes = std::vector<double>(static_cast<std::size_t>(length))};
      for (double& gene : e.genes) gene = random.gene();
      genomes.push_back(std::move(e));
    }
    return genomes;
  }
  // Elites by cell, so that a draw names the same elite whatever the map's layout in memory.
  std::vector<const Elite*> elites;
  for (const auto& [cell, elite] : archive_.elites()) elites.push_back(&elite);
  for (int k = 0; k < settings_.batch_size; ++k) {
    const Elite& parent = *elites[random.below(elites.size())];
    Elite child{.id = next_id++, .genes = parent.genes};
    mutate(child.genes, config_.ga.mutations_per_genome, random);
    genomes.push_back(std::move(child));
  }
  return genomes;
}

const Batch& MapElitesRun::ask() {
  const int batch = batches_done_;
  {
    const std::lock_guard lock(board_.mutex);
    board_.generation = batch;
    board_.state = RunPhase::kEvaluating;
  }
  Asked& asked = asked_.emplace(Asked{.random = random_, .next_id = next_id_});
  asked.genomes = breed(batch, asked.random, asked.next_id);
  asked.batch.tasks.reserve(asked.genomes.size());
  for (const Elite& g : asked.genomes) {
    asked.batch.tasks.push_back({.genome_id = g.id, .generation = static_cast<std::uint32_t>(batch), .genes = g.genes});
  }
  asked.batch.settings = batch_settings(batch);
  return asked.batch;
}

void MapElitesRun::tell(const std::vector<EvaluationResult>& results, const Evaluator&) {
  const int batch = batches_done_;
  std::vector<Elite>& genomes = asked_->genomes;
  // In task order: the archive is the same whatever order the results arrived in.
  int inserted = 0;
  std::set<std::size_t> changed = std::move(immigrated_);
  immigrated_.clear();
  for (std::size_t k = 0; k < genomes.size(); ++k) {
    genomes[k].result = results[k];
    if (archive_.insert(genomes[k])) {
      ++inserted;
      changed.insert(*archive_.cell_of(*genomes[k].result.descriptors));
    }
  }
  random_ = asked_->random;
  next_id_ = asked_->next_id;
  batches_done_ = batch + 1;
  const Elite* best = archive_.best();
  BatchStats stats{.batch = batch,
                   .evaluations = (rows_.empty() ? 0 : rows_.back().evaluations) + genomes.size(),
                   .elites = archive_.elites().size(),
                   .coverage = archive_.coverage(),
                   .qd_score = archive_.qd_score(),
                   .best = best != nullptr ? best->result.fitness : 0.0,
                   .best_cell = best != nullptr ? *archive_.cell_of(*best->result.descriptors) : 0,
                   .inserted = inserted};
  asked_.reset();
  rows_.push_back(stats);
  nlohmann::json archive = {{"shape", shape_json(archive_.shape())}, {"batch", batch}, {"elites", archive_.to_json()}};
  write_file_atomically(config_.out / "archive.json", archive.dump() + "\n");
  for (std::size_t cell : changed) write_elite(cell, archive_.elites().at(cell));
  std::ofstream(config_.out / "qd.csv", std::ios::app) << qd_csv_row(stats) << "\n";
  save(checkpoint_path(config_.out));  // last: a crash before it leaves the previous batch's, which resume rewrites from
  show(stats, results);
}

nlohmann::json MapElitesRun::emigrants(int n) const {
  std::vector<const Elite*> elites;  // in cell order, then fittest first (a tie to the lower cell)
  for (const auto& [cell, elite] : archive_.elites()) elites.push_back(&elite);
  std::stable_sort(elites.begin(), elites.end(),
                   [](const Elite* a, const Elite* b) { return a->result.fitness > b->result.fitness; });
  GridArchive best(archive_.shape());
  for (std::size_t k = 0; k < elites.size() && k < static_cast<std::size_t>(n); ++k) best.insert(*elites[k]);
  return best.to_json();
}

void MapElitesRun::immigrate(const nlohmann::json& migrants) {
  const GridArchive incoming = GridArchive::from_json(archive_.shape(), migrants);
  std::size_t taken = 0;
  for (const auto& [cell, elite] : incoming.elites()) {
    if (archive_.insert(elite)) {
      immigrated_.insert(cell);
      ++taken;
    }
  }
  log::get()->info("{}: {} of {} immigrants took their cells", config_.out.string(), taken, incoming.elites().size());
}

void MapElitesRun::finish() {
  if (const Elite* best = archive_.best()) {
    write_file_atomically(config_.out / "best.json", elite_file(*archive_.cell_of(*best->result.descriptors), *best));
  }
  const std::lock_guard lock(board_.mutex);
  board_.state = RunPhase::kFinished;
  board_.generation = total_batches();
}

std::string MapElitesRun::summary() const {
  const BatchStats& last = rows_.back();
  return fmt::format("run finished: {} elites ({:.1f}% of the cells), QD-score {:.2f}, best {:.3f}; archive in {}",
                     last.elites, 100 * last.coverage, last.qd_score, last.best, config_.out.string());
}

void MapElitesRun::save(const std::filesystem::path& checkpoint) const {
  nlohmann::json rows = nlohmann::json::array();
  for (const BatchStats& row : rows_) rows.push_back(row_json(row));
  save_sealed_checkpoint(checkpoint, {{"fingerprint", fingerprint_}, {"batches_done", batches_done_},
                                      {"random", random_.state()},   {"next_id", next_id_},
                                      {"rows", std::move(rows)},     {"archive", archive_.to_json()}});
}

std::string MapElitesRun::elite_file(std::size_t cell, const Elite& elite) const {
  GenomeFile file{.controller = config_.evaluation.controller,
                  .genes = elite.genes,
                  .fitness = elite.result.fitness,
                  .origin = fmt::format("{} map-elites cell {} genome {}", run_id(config_), cell, elite.id),
                  .settings = config_.evaluation.model,
                  .evaluation_steps = config_.evaluation.steps,
                  .body = body_reference(config_.evaluation.body.get())};
  return run_genome_text(file, elite.id, &elite.result, {{"cell", cell}, {"coordinates", archive_.coordinates(cell)}});
}

void MapElitesRun::write_elite(std::size_t cell, const Elite& elite) const {
  std::filesystem::create_directories(config_.out / "elites");
  write_file_atomically(config_.out / "elites" / fmt::format("{:06d}.json", cell), elite_file(cell, elite));
}

void MapElitesRun::show(const BatchStats& stats, const std::vector<EvaluationResult>& results) {
  {
    const std::lock_guard lock(board_.mutex);
    board_.best = stats.best;
    board_.generations_this_session += 1;
    // A history row per batch: the archive's best, the batch's mean, its walks' stops.
    GenerationStats row{.generation = stats.batch, .best = stats.best, .median = std::nan(""),
                        .worst = std::nan(""), .evaluations = static_cast<int>(results.size())};
    double total = 0;
    for (const EvaluationResult& r : results) {
      ++board_.evaluations_by_stop[static_cast<std::size_t>(r.stop)];
      ++row.stops[static_cast<std::size_t>(r.stop)];
      total += r.fitness;
    }
    row.mean = results.empty() ? std::nan("") : total / static_cast<double>(results.size());
    board_.history.push_back(GenerationRow{.stats = row});
  }
  log::get()->info("batch {}/{}: {} evaluations, {} elites ({:.1f}% of {} cells), QD-score {:.2f}, best {:.3f} (cell {}), "
                   "{} new elites",
                   stats.batch, total_batches() - 1, stats.evaluations, stats.elites, 100 * stats.coverage,
                   archive_.shape().size(), stats.qd_score, stats.best, stats.best_cell, stats.inserted);
}

namespace {

struct MapElitesFields {
  template <typename Config, typename Visitor>
  static void visit(Config& c, Visitor&& visit) {
    visit("map_descriptors", c.descriptors,
          "with map-elites: 1-3 gait descriptors the grid is over, comma-separated (phase_lag, step_frequency, "
          "stride_length, duty_factor, knee_angle, waist_height, veer)",
          Unbounded{});
    visit("map_ranges", c.ranges,
          "with map-elites: MIN:MAX per descriptor, comma-separated; \"\" for each one's default range", Unbounded{});
    visit("map_cells", c.cells, "with map-elites: cells per descriptor", Range{1, 1'000'000});
    visit("map_initial_batch", c.initial_batch, "with map-elites: random genomes first", Range{1, 1'000'000});
    visit("map_batch_size", c.batch_size, "with map-elites: mutated copies of uniformly drawn elites per batch",
          Range{1, 1'000'000});
    visit("map_batches", c.batches, "with map-elites: batches after the initial one", Range{0, 10'000'000});
  }
};

}  // namespace

AlgorithmKind map_elites_kind() {
  auto check = [](const MasterConfig& c) {
    (void)archive_shape(c.searches.of<MapElitesConfig>("map-elites"));  // names a bad descriptor, range or size
    if (c.evaluation.body && c.evaluation.body->leg_count() != 2) {
      throw std::invalid_argument("--algorithm map-elites: the gait descriptors are a biped's; body '" +
                                  c.evaluation.body->name + "' has " + std::to_string(c.evaluation.body->leg_count()) +
                                  " legs");
    }
    auto refuse = [](const std::string& what) {
      throw std::invalid_argument("--algorithm map-elites cannot be used with " + what);
    };
    if (!c.initial_population.empty()) refuse("--initial-population (its first batch is random)");
    if (c.evaluation.model.evaluation_cutoff_factor > 0) {
      refuse("--evaluation-cutoff-factor (the cut-off needs the GA's survivors, and would end the walks it measures)");
    }
    if (c.checkpoint_interval_s > 0) refuse("--checkpoint-interval-s (it checkpoints after every batch)");
  };
  auto make = [](const MasterConfig& c, ProgressBoard& board) -> std::unique_ptr<Run> {
    if (c.islands.count > 1) return std::make_unique<IslandPool>(c, board);
    return std::make_unique<MapElitesRun>(c, board);
  };
  return {.name = "map-elites",
          .help = "an archive of the best genome for each kind of gait, Mouret & Clune 2015",
          .settings = [] { return std::make_unique<SettingsOf<MapElitesConfig, MapElitesFields>>(); },
          .group = "MAP-Elites",
          .section = "map_elites",
          .budget = "map_batches",
          .migrates = true,
          .check = check,
          .make = make};
}

}  // namespace bipedevo
