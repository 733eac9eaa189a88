// A run's output folder: written on the writer thread, reported once on disk, and a write that
// fails ends the run with its reason.
#include "master/evolution.h"

#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/sim/evaluation.h"
#include "common/sim/genome.h"
#include "common/util/json_file.h"
#include "master/local_evaluator.h"
#include "tests/common/sim/sim_test_support.h"

namespace bipedevo {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class EvolutionTest : public ::testing::Test {
 protected:
  std::filesystem::path out_ =
      std::filesystem::temp_directory_path() / ("bipedevo-evolution-test-" + std::to_string(::getpid()));
  MasterConfig config_;
  ProgressBoard board_;

  void SetUp() override {
    std::filesystem::remove_all(out_);
    config_.out = out_;
    config_.ga.proportion_to(8);
    config_.ga.generations = 4;
    config_.evaluation = {.controller = Controller::kDecoupled, .steps = 200, .model = ModelConfig{}};
  }
  void TearDown() override { std::filesystem::remove_all(out_); }
};

TEST_F(EvolutionTest, EveryGenerationReportedIsOnDisk) {
  Evolution evolution(config_, board_);
  LocalEvaluator evaluator(1);
  evolution.run(evaluator);
  const std::lock_guard lock(board_.mutex);
  ASSERT_EQ(board_.history.size(), 4u);
  for (int g = 0; g < 4; ++g) EXPECT_TRUE(std::filesystem::exists(out_ / "generations" / fmt::format("{:04d}.json", g)));
  EXPECT_EQ(load_checkpoint(out_ / "checkpoint.json").generations_done, 4);
  EXPECT_EQ(board_.state, RunPhase::kFinished);
}

TEST_F(EvolutionTest, AFailedWriteEndsTheRunNamingThePath) {
  Evolution evolution(config_, board_);
  std::filesystem::remove_all(out_ / "generations");  // generation 0's best cannot be written
  LocalEvaluator evaluator(1);
  EXPECT_THAT([&] { evolution.run(evaluator); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  AllOf(HasSubstr("generations/0000.json.tmp"), HasSubstr("cannot create"))));
  const std::lock_guard lock(board_.mutex);
  EXPECT_TRUE(board_.history.empty());  // nothing reported that is not on disk
  EXPECT_FALSE(std::filesystem::exists(out_ / "checkpoint.json"));
}

TEST_F(EvolutionTest, ResampledNoiseReEvaluatesTheSurvivorsAndTheBestReproducesFromItsFile) {
  ModelConfig& model = config_.evaluation.model;
  model.evaluation_push_force = 40;
  model.evaluation_push_interval_steps = 100;
  model.evaluation_noise_trials = 2;
  config_.evaluation.steps = 400;
  config_.ga.proportion_to(16);
  model.evaluation_noise_resample = true;
  Evolution evolution(config_, board_);
  LocalEvaluator evaluator(1);
  evolution.run(evaluator);
  const RunState& state = evolution.state();
  // Every genome of every generation evaluated (twins share one evaluation), none from the cache.
  for (const GenerationStats& stats : state.stats) EXPECT_EQ(stats.evaluations + stats.cache_hits, 16);
  // The best, evaluated under the last generation's round, reproduces from its file alone.
  const GenomeFile best = load_genome_file(out_ / "best.json");
  ASSERT_TRUE(best.settings.has_value());
  EXPECT_EQ(best.settings->evaluation_noise_round, config_.ga.generations);
  const EvaluationResult again =
      evaluate_genome(best.genes, {.controller = best.controller, .steps = 400, .model = *best.settings});
  EXPECT_EQ(again.fitness, best.fitness);
  // Another round is other noise: some genome of the last population scores differently.
  EvaluationSettings other = config_.evaluation;
  other.model.evaluation_noise_round = config_.ga.generations + 1;
  int differ = 0;
  for (const Individual& individual : state.population) {
    differ += evaluate_genome(individual.genes, other).fitness != individual.fitness() ? 1 : 0;
  }
  EXPECT_GT(differ, 0);
}

TEST_F(EvolutionTest, WithoutResamplingSurvivorsKeepTheirFitness) {
  config_.ga.proportion_to(16);
  Evolution evolution(config_, board_);
  LocalEvaluator evaluator(1);
  evolution.run(evaluator);
  for (const GenerationStats& stats : evolution.state().stats) {
    EXPECT_EQ(stats.evaluations + stats.cache_hits, stats.generation == 0 ? 16 : 16 - config_.ga.survivors);
  }
}

// --initial-population: generation 0 is the other run's last population, best first, scored
// afresh under this run's settings (here the same, so the same fitnesses); config.json names its
// genomes, and a resume after the file changed is refused.
TEST_F(EvolutionTest, ASeededRunStartsFromTheOtherRunsPopulationAndRefusesAChangedOne) {
  const std::filesystem::path first = out_ / "first";
  MasterConfig seeding = config_;
  seeding.out = first;
  {
    ProgressBoard board;
    Evolution evolution(seeding, board);
    LocalEvaluator evaluator(1);
    evolution.run(evaluator);
  }
  std::vector<Individual> last = load_checkpoint(first / "checkpoint.json").population;
  sort_by_fitness(last);

  config_.out = out_ / "seeded";
  config_.ga.generations = 1;
  config_.initial_population = first;
  read_initial_population(config_);
  ASSERT_EQ(config_.initial_genes.size(), last.size());
  {
    ProgressBoard board;
    Evolution evolution(config_, board);
    LocalEvaluator evaluator(1);
    evolution.run(evaluator);
    const std::vector<Individual>& generation0 = evolution.state().population;
    ASSERT_EQ(generation0.size(), last.size());
    for (std::size_t i = 0; i < last.size(); ++i) {
      EXPECT_EQ(generation0[i].genes, last[i].genes);
      EXPECT_EQ(generation0[i].origin, Origin::kSeeded);
      EXPECT_EQ(generation0[i].fitness(), last[i].fitness());
    }
  }
  EXPECT_EQ(read_json_file(config_.out / "config.json").at("initial_population").at("genomes").get<int>(), 8);

  // The seeding run goes on: its population, and so the seed, is another one.
  seeding.resume = true;
  seeding.ga.generations = 5;
  {
    ProgressBoard board;
    Evolution evolution(seeding, board);
    LocalEvaluator evaluator(1);
    evolution.run(evaluator);
  }
  MasterConfig resumed = config_;
  resumed.resume = true;
  resumed.ga.generations = 2;
  read_initial_population(resumed);
  ProgressBoard board;
  EXPECT_THAT([&] { Evolution evolution(resumed, board); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("another configuration")));
}

// The cut-off: walks that can no longer pass the worst survivor stop "hopeless", score at most
// its fitness and so never survive; here (as in docs/studies/lasting-walkers.md's runs) it cuts
// no walk that would have survived, so the run keeps the uncut run's bests; the best's file
// carries no cut-off and reproduces its fitness; stats.csv gains the "hopeless" column.
TEST_F(EvolutionTest, TheCutOffStopsWalksThatCannotSurviveAndKeepsTheRunsBests) {
  config_.evaluation.steps = 600;
  config_.ga.proportion_to(40);
  config_.ga.generations = 8;
  MasterConfig uncut_config = config_;
  uncut_config.out = out_ / "uncut";
  ProgressBoard uncut_board;
  Evolution uncut(uncut_config, uncut_board);
  LocalEvaluator one(1);
  uncut.run(one);

  config_.out = out_ / "cut";
  config_.evaluation.model.evaluation_cutoff_factor = 2;
  Evolution cut(config_, board_);
  LocalEvaluator two(2);
  cut.run(two);

  const std::vector<GenerationStats>& a = uncut.state().stats;
  const std::vector<GenerationStats>& b = cut.state().stats;
  ASSERT_EQ(a.size(), b.size());
  int hopeless = 0;
  for (std::size_t g = 0; g < a.size(); ++g) {
    EXPECT_EQ(b[g].best, a[g].best) << "generation " << g;
    EXPECT_EQ(b[g].best_id, a[g].best_id) << "generation " << g;
    EXPECT_EQ(a[g].stops[static_cast<std::size_t>(StopReason::kHopeless)], 0);
    hopeless += b[g].stops[static_cast<std::size_t>(StopReason::kHopeless)];
  }
  EXPECT_GT(hopeless, 0) << "the cut-off cut nothing: the test shows nothing";
  // The survivors (the best half of the last population) hold no cut walk.
  std::vector<Individual> population = cut.state().population;
  sort_by_fitness(population);
  for (int i = 0; i < config_.ga.survivors; ++i) EXPECT_NE(population[static_cast<std::size_t>(i)].result->stop, StopReason::kHopeless);

  const GenomeFile best = load_genome_file(config_.out / "best.json");
  ASSERT_TRUE(best.settings.has_value());
  EXPECT_EQ(best.settings->evaluation_cutoff_speed_ul_per_step, 0);
  EXPECT_EQ(evaluate_genome(best.genes, {.controller = best.controller, .steps = 600, .model = *best.settings}).fitness,
            best.fitness);
  EXPECT_THAT(testing_support::read_file(config_.out / "stats.csv"), HasSubstr(",unstable,hopeless,best_id\n"));
  EXPECT_THAT(testing_support::read_file(uncut_config.out / "stats.csv"), HasSubstr(",unstable,best_id\n"));
}

}  // namespace
}  // namespace bipedevo
