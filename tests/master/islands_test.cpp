// Runs of islands: without migration each island is the single run of its seed, byte for byte;
// with migration the run is a function of seed and configuration (not of the evaluator's threads,
// nor of a stop and a resume); and the configuration's refusals name the problem.
#include "master/islands.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/util/json_file.h"
#include "master/local_evaluator.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return text.str();
}

// Everything of a run folder that is a function of seed and configuration: every file but the
// wall-clock ones, and the checkpoint without its timing.
std::map<std::string, std::string> results_of(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), folder).string();
    const std::string file = entry.path().filename().string();
    if (file == "timing.csv" || file == ".lock" || file == "config.json") continue;
    if (file == "checkpoint.json") {
      nlohmann::json body = nlohmann::json::parse(read_json_file(entry.path()).at("body").get<std::string>());
      body.erase("timing");
      files[name] = body.dump();
    } else {
      files[name] = read_file(entry.path());
    }
  }
  return files;
}

class IslandsTest : public ::testing::Test {
 protected:
  std::filesystem::path root_ =
      std::filesystem::temp_directory_path() / ("bipedevo-islands-test-" + std::to_string(::getpid()));
  MasterConfig config_;

  void SetUp() override {
    std::filesystem::remove_all(root_);
    config_.ga.proportion_to(8);
    config_.ga.generations = 5;
    config_.ga.seed = 11;
    config_.evaluation = {.controller = Controller::kDecoupled, .steps = 200, .model = ModelConfig{}};
    config_.islands = {.count = 3, .migration_interval = 2, .migrants = 2, .topology = Topology::kRing};
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path run(const std::string& name, int threads, MasterConfig config) {
    config.out = root_ / name;
    ProgressBoard board;
    LocalEvaluator evaluator(threads);
    if (config.islands.count > 1) {
      IslandRun islands(config, board);
      islands.run(evaluator);
    } else {
      Evolution evolution(config, board);
      evolution.run(evaluator);
    }
    return config.out;
  }
};

TEST(MigrationTargets, EveryIslandSendsToAnotherAndReceivesFromOne) {
  IslandConfig ring{.count = 4, .migration_interval = 1, .migrants = 1, .topology = Topology::kRing};
  EXPECT_EQ(migration_targets(ring, 5, 3), (std::vector<int>{1, 2, 3, 0}));
  IslandConfig random = ring;
  random.count = 9;
  random.topology = Topology::kRandom;
  std::set<std::vector<int>> seen;
  for (int generation = 1; generation <= 20; ++generation) {
    const std::vector<int> targets = migration_targets(random, 5, generation);
    EXPECT_EQ(targets, migration_targets(random, 5, generation));  // a function of seed and generation
    std::set<int> received;
    for (int k = 0; k < random.count; ++k) {
      EXPECT_NE(targets[static_cast<std::size_t>(k)], k);
      received.insert(targets[static_cast<std::size_t>(k)]);
    }
    EXPECT_EQ(received.size(), 9u);
    seen.insert(targets);
  }
  EXPECT_GT(seen.size(), 15u);  // drawn afresh at each migration
}

TEST_F(IslandsTest, WithoutMigrationIslandKIsTheSingleRunOfSeedPlusK) {
  config_.islands.migration_interval = 0;
  const auto islands = run("islands", 2, config_);
  for (int k = 0; k < config_.islands.count; ++k) {
    MasterConfig single = config_;
    single.islands = IslandConfig{};
    single.ga.seed = config_.ga.seed + static_cast<std::uint64_t>(k);
    const auto alone = run("single" + std::to_string(k), 1, single);
    EXPECT_EQ(results_of(island_folder(islands, k)), results_of(alone)) << "island " << k;
    EXPECT_EQ(read_file(island_folder(islands, k) / "config.json"), read_file(alone / "config.json"));
  }
  EXPECT_TRUE(std::filesystem::is_empty(islands / "migrations"));
}

TEST_F(IslandsTest, MigrantsArriveAndTheRunDoesNotDependOnTheThreads) {
  const auto one = run("one", 1, config_);
  const auto three = run("three", 3, config_);
  EXPECT_EQ(results_of(one), results_of(three));
  // Migrations into generations 2 and 4, each island's best 2 to the next: one file per island.
  const nlohmann::json from0 = read_json_file(one / "migrations" / "0002-from-000.json");
  EXPECT_EQ(from0.at("to"), 1);
  EXPECT_EQ(from0.at("genomes").size(), 2u);
  EXPECT_EQ(read_json_file(one / "migrations" / "0002-from-002.json").at("to"), 0);
  EXPECT_TRUE(std::filesystem::exists(one / "migrations" / "0004-from-001.json"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(one / "migrations"), {}), 6);
  // The run's table: one row per generation, every island's evaluations counted.
  const std::string stats = read_file(one / "stats.csv");
  EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), 6);
  EXPECT_THAT(stats, HasSubstr("\n0,"));
  EXPECT_EQ(read_json_file(one / "best.json").contains("island"), true);
  // Migration changes the islands: island 1 is not the single run of its seed.
  MasterConfig single = config_;
  single.islands = IslandConfig{};
  single.ga.seed = config_.ga.seed + 1;
  EXPECT_NE(results_of(island_folder(one, 1)), results_of(run("single", 1, single)));
}

TEST_F(IslandsTest, AResumedRunEqualsOneThatNeverStopped) {
  const auto whole = run("whole", 2, config_);
  MasterConfig first = config_;
  first.ga.generations = 3;  // stops after the migration into generation 2
  const auto resumed = run("resumed", 2, first);
  MasterConfig rest = config_;
  rest.resume = true;
  run("resumed", 1, rest);
  EXPECT_EQ(results_of(whole), results_of(resumed));
}

TEST_F(IslandsTest, AnIslandOfAMigratingRunIsNotResumedAlone) {
  const auto islands = run("islands", 2, config_);
  MasterConfig island = master_config_from_json(read_json_file(island_folder(islands, 1) / "config.json"));
  EXPECT_THAT(testing_support::error_of([&] { island.validate(); }),
              HasSubstr("island 1 of 3 of the run decoupled-seed11"));
  MasterConfig changed = config_;
  changed.islands.migrants = 3;
  changed.resume = true;
  changed.out = islands;
  ProgressBoard board;
  EXPECT_THAT(testing_support::error_of([&] { IslandRun refused(changed, board); }),
              HasSubstr("made under another configuration"));
  MasterConfig again = config_;
  again.out = islands;
  EXPECT_THAT(testing_support::error_of([&] { IslandRun refused(again, board); }), HasSubstr("already holds a run"));
}

TEST(IslandConfig, RefusalsNameTheProblem) {
  MasterConfig c;
  c.islands = {.count = 4, .migration_interval = 5, .migrants = 0};
  EXPECT_THAT(testing_support::error_of([&] { c.validate(); }), HasSubstr("--migrants 0 with --migration-interval 5"));
  c.islands.migrants = 101;
  EXPECT_THAT(testing_support::error_of([&] { c.validate(); }), HasSubstr("more than half of --population 200"));
  c.islands.migrants = 5;
  c.ga.generations = 5;
  EXPECT_THAT(testing_support::error_of([&] { c.validate(); }),
              HasSubstr("--migration-interval 5 with --generations 5: no migration would happen"));
  c.ga.generations = 300;
  c.islands.count = 1000;
  c.ga.proportion_to(20'000);
  EXPECT_THAT(testing_support::error_of([&] { c.validate(); }),
              HasSubstr("--islands 1000 of --population 20000 is 20000000 genomes held in memory, more than 10000000"));
  c.islands.count = 4;
  c.ga.proportion_to(200);
  c.serve = true;
  c.local_threads = 0;
  EXPECT_THAT(testing_support::error_of([&] { c.validate(); }), HasSubstr("--serve runs no GA: it has no islands"));
  c.serve = false;
  c.islands.count = 1001;
  EXPECT_EQ(testing_support::error_of([&] { c.validate(); }), "--islands must be in [1, 1000], got 1001");
  Topology topology{};
  EXPECT_THAT(testing_support::error_of([&] { from_string("star", topology); }),
              HasSubstr("topology must be ring or random, got \"star\""));
}

TEST(IslandConfig, OneIslandWritesTheConfigOfToday) {
  MasterConfig c;
  EXPECT_FALSE(to_json(c).contains("islands"));
  c.islands.count = 2;
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("islands").at("migration_interval"), 10);
  EXPECT_EQ(j.at("islands").at("topology"), "ring");
  EXPECT_EQ(master_config_from_json(j).islands, c.islands);
  EXPECT_NE(results_fingerprint(c), results_fingerprint(MasterConfig{}));
}

}  // namespace
}  // namespace bipedevo
