#include "master/run_state.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

class CheckpointTest : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("bipedevo-checkpoint-test-" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  RunState sample() {
    RunState state;
    state.run_id = "decoupled-seed4";
    state.config_fingerprint = "abc";
    state.random = Random(4);
    state.random.uniform01();
    std::uint64_t next_id = 0;
    state.population = random_population(6, 60, state.random, next_id);
    for (auto& individual : state.population) {
      individual.result = EvaluationResult{.fitness = 0.1 * static_cast<double>(individual.id), .steps = 12,
                                           .stop = StopReason::kFell};
    }
    state.next_id = next_id;
    state.generations_done = 1;
    state.stats.push_back(compute_stats(0, state.population, 6, 0));
    state.timing.push_back({.generation = 0, .evaluations = 6, .eval_seconds = 0.5, .wall_seconds = 0.6});
    state.evaluations_total = 6;
    return state;
  }
};

TEST_F(CheckpointTest, RoundTripsEverythingResumeNeeds) {
  const RunState state = sample();
  save_checkpoint(dir_ / "checkpoint.json", state);
  const RunState back = load_checkpoint(dir_ / "checkpoint.json");
  EXPECT_EQ(back.run_id, state.run_id);
  EXPECT_TRUE(back.random == state.random);
  EXPECT_EQ(back.next_id, state.next_id);
  ASSERT_EQ(back.population.size(), state.population.size());
  for (std::size_t i = 0; i < back.population.size(); ++i) {
    EXPECT_EQ(back.population[i].genes, state.population[i].genes);
    EXPECT_EQ(back.population[i].fitness(), state.population[i].fitness());
    EXPECT_EQ(back.population[i].result->stop, StopReason::kFell);
  }
  EXPECT_EQ(back.stats[0].best, state.stats[0].best);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "checkpoint.json.tmp"));
}

// The stop counts of a run without the cut-off are written as before it existed (five), and
// read back with "hopeless" at 0; a run with cut walks keeps their count.
TEST_F(CheckpointTest, StopCountsWithoutTheCutOffKeepTheirFormerForm) {
  RunState state = sample();
  nlohmann::json j = state.stats[0];
  EXPECT_EQ(j.at("stops").size(), 5u);
  EXPECT_EQ(j.at("stops")[1], 6);  // six fell
  GenerationStats back = j.get<GenerationStats>();
  EXPECT_EQ(back.stops, state.stats[0].stops);
  state.stats[0].stops[static_cast<std::size_t>(StopReason::kHopeless)] = 4;
  j = state.stats[0];
  EXPECT_EQ(j.at("stops").size(), 6u);
  back = j.get<GenerationStats>();
  EXPECT_EQ(back.stops[static_cast<std::size_t>(StopReason::kHopeless)], 4);
  j["stops"].push_back(1);
  EXPECT_THROW((void)j.get<GenerationStats>(), std::invalid_argument);
}

TEST_F(CheckpointTest, RefusesATruncatedCheckpoint) {
  save_checkpoint(dir_ / "checkpoint.json", sample());
  const auto size = std::filesystem::file_size(dir_ / "checkpoint.json");
  std::filesystem::resize_file(dir_ / "checkpoint.json", size / 2);
  try {
    load_checkpoint(dir_ / "checkpoint.json");
    FAIL() << "accepted a truncated checkpoint";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("checkpoint refused"));
    EXPECT_THAT(e.what(), HasSubstr("not valid JSON"));
  }
}

TEST_F(CheckpointTest, RefusesACheckpointWhoseContentWasAltered) {
  save_checkpoint(dir_ / "checkpoint.json", sample());
  std::string text;
  {
    std::ifstream in(dir_ / "checkpoint.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("decoupled-seed4");
  text.replace(at, 15, "decoupled-seed5");
  std::ofstream(dir_ / "checkpoint.json") << text;
  EXPECT_THROW(
      {
        try {
          load_checkpoint(dir_ / "checkpoint.json");
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr("checksum mismatch"));
          throw;
        }
      },
      std::runtime_error);
}

TEST_F(CheckpointTest, RefusesAMissingCheckpointNamingThePath) {
  try {
    load_checkpoint(dir_ / "nothing.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("nothing.json"));
  }
}

// --initial-population reads a run folder's checkpoint, best first, and names what it refuses:
// another controller's genomes, more genomes than the population.
TEST_F(CheckpointTest, AnInitialPopulationIsTheCheckpointsBestFirstAndItsRefusalsAreNamed) {
  const RunState state = sample();  // decoupled genomes, fitness rising with the id
  save_checkpoint(dir_ / "checkpoint.json", state);
  const auto genes = load_initial_population(dir_, Controller::kDecoupled, layout_for(Controller::kDecoupled), 6);
  ASSERT_EQ(genes.size(), 6u);
  EXPECT_EQ(genes.front(), state.population.back().genes);
  EXPECT_EQ(genes.back(), state.population.front().genes);
  try {
    (void)load_initial_population(dir_, Controller::kGlobal, layout_for(Controller::kGlobal), 6);
    FAIL() << "another controller's genomes accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("--initial-population " + dir_.string() + ": genome 5: genome for "
                                        "controller global must have 72 genes, got 60"));
  }
  try {
    (void)load_initial_population(dir_ / "checkpoint.json", Controller::kDecoupled, layout_for(Controller::kDecoupled), 4);
    FAIL() << "more genomes than the population accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("6 genomes, more than --population 4"));
  }
}

// A genome file (a run's best.json) gives its one genome; another controller's genome file, or a
// file that is neither a genome file nor a checkpoint, is refused by name.
TEST_F(CheckpointTest, AnInitialPopulationFromAGenomeFileIsItsOneGenome) {
  const RunState state = sample();
  const GenomeFile best{.controller = Controller::kDecoupled, .genes = state.population[2].genes, .fitness = 1.5};
  save_genome_file(dir_ / "best.json", best);
  EXPECT_EQ(load_initial_population(dir_ / "best.json", Controller::kDecoupled, layout_for(Controller::kDecoupled), 6),
            std::vector<std::vector<double>>{best.genes});
  try {
    (void)load_initial_population(dir_ / "best.json", Controller::kGlobal, layout_for(Controller::kGlobal), 6);
    FAIL() << "another controller's genome file accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("--initial-population " + (dir_ / "best.json").string() +
                                        ": a decoupled genome, not a global one"));
  }
  std::ofstream(dir_ / "other.json") << R"({"generation": 3})";
  try {
    (void)load_initial_population(dir_ / "other.json", Controller::kDecoupled, layout_for(Controller::kDecoupled), 6);
    FAIL() << "a file that is neither a genome file nor a checkpoint accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("not a bipedevo checkpoint"));
  }
}

TEST(Stats, ComputesBestMeanMedianWorstAndStopCounts) {
  std::vector<Individual> population(4);
  const double fitness[] = {1.0, 4.0, 2.0, 3.0};
  for (int i = 0; i < 4; ++i) {
    population[i].id = static_cast<std::uint64_t>(i);
    population[i].result = EvaluationResult{.fitness = fitness[i], .steps = 1,
                                            .stop = i == 0 ? StopReason::kTwisted : StopReason::kCompleted};
  }
  const GenerationStats s = compute_stats(7, population, 4, 1);
  EXPECT_EQ(s.best, 4.0);
  EXPECT_EQ(s.worst, 1.0);
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.best_id, 1u);
  EXPECT_EQ(s.stops[static_cast<int>(StopReason::kTwisted)], 1);
  EXPECT_EQ(s.stops[static_cast<int>(StopReason::kCompleted)], 3);
}

}  // namespace
}  // namespace bipedevo
