// MAP-Elites: the archive's cells and its rule, the configuration's refusals, and runs that are a
// function of seed and configuration (not of the evaluator's threads, nor of a stop and a resume).
#include "master/map_elites.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/util/json_file.h"
#include "master/local_evaluator.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;
using testing_support::error_of;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

GaitDescriptors descriptors(double lag, double frequency) {
  GaitDescriptors d;
  d.fill(std::nan(""));
  d[static_cast<std::size_t>(GaitDescriptor::kPhaseLag)] = lag;
  d[static_cast<std::size_t>(GaitDescriptor::kStepFrequency)] = frequency;
  return d;
}

Elite elite(std::uint64_t id, double fitness, GaitDescriptors d) {
  Elite e{.id = id, .genes = {0.5}};
  e.result.fitness = fitness;
  e.result.descriptors = d;
  return e;
}

TEST(GridArchive, CellsClipIntoTheRangeAndAnUndefinedDescriptorHasNone) {
  const GridArchive archive(archive_shape(MapElitesConfig{.cells = 10}));  // phase_lag 0-360 x step_frequency 0-10
  EXPECT_EQ(archive.cell_of(descriptors(0, 0)), 0u);
  EXPECT_EQ(archive.cell_of(descriptors(180, 2.5)), 52u);  // row 5, column 2
  EXPECT_EQ(archive.coordinates(52), (std::vector<int>{5, 2}));
  EXPECT_EQ(archive.cell_of(descriptors(360, 99)), 99u);   // the top edge and beyond: the last cell
  EXPECT_EQ(archive.cell_of(descriptors(-5, -1)), 0u);
  EXPECT_EQ(archive.cell_of(descriptors(std::nan(""), 1)), std::nullopt);
}

TEST(GridArchive, ACellKeepsItsFittestAndATieKeepsTheEarlier) {
  GridArchive archive(archive_shape(MapElitesConfig{.cells = 10}));
  EXPECT_TRUE(archive.insert(elite(1, 2.0, descriptors(180, 2.5))));
  EXPECT_FALSE(archive.insert(elite(2, 2.0, descriptors(181, 2.6))));
  EXPECT_FALSE(archive.insert(elite(3, 1.0, descriptors(182, 2.7))));
  EXPECT_TRUE(archive.insert(elite(4, 3.0, descriptors(183, 2.8))));
  EXPECT_TRUE(archive.insert(elite(5, -1.0, descriptors(10, 9))));
  EXPECT_FALSE(archive.insert(elite(6, 9.0, descriptors(std::nan(""), 9))));
  ASSERT_EQ(archive.elites().size(), 2u);
  EXPECT_EQ(archive.elites().at(52).id, 4u);
  EXPECT_DOUBLE_EQ(archive.coverage(), 0.02);
  EXPECT_DOUBLE_EQ(archive.qd_score(), 3.0);  // the walk backwards adds nothing
  EXPECT_EQ(archive.best()->id, 4u);
  const GridArchive back = GridArchive::from_json(archive.shape(), archive.to_json());
  EXPECT_EQ(back.to_json(), archive.to_json());
  MapElitesConfig other{.cells = 5};
  EXPECT_THAT(error_of([&] { (void)GridArchive::from_json(archive_shape(other), archive.to_json()); }),
              HasSubstr("elite 5 is recorded in cell 9, which its descriptors do not fall in"));
}

TEST(ArchiveShape, BadInputIsNamed) {
  auto error = [](MapElitesConfig c) { return error_of([&] { (void)archive_shape(c); }); };
  EXPECT_THAT(error({.descriptors = "phase_lag,cadence"}), HasSubstr("unknown gait descriptor \"cadence\""));
  EXPECT_THAT(error({.descriptors = "phase_lag,phase_lag"}), HasSubstr("names phase_lag twice"));
  EXPECT_THAT(error({.descriptors = "phase_lag,step_frequency,veer,knee_angle"}), HasSubstr("1 to 3 descriptors, got 4"));
  EXPECT_THAT(error({.descriptors = "veer", .ranges = "1:1"}), HasSubstr("veer's range 1:1 has min >= max"));
  EXPECT_THAT(error({.descriptors = "veer", .ranges = "0:x"}), HasSubstr("\"0:x\" is not MIN:MAX"));
  EXPECT_THAT(error({.descriptors = "veer,knee_angle", .ranges = "0:1"}), HasSubstr("gives 1 ranges for 2 descriptors"));
  EXPECT_THAT(error({.descriptors = "phase_lag,step_frequency,veer", .cells = 200}),
              HasSubstr("8000000 cells, more than 1000000"));
  const ArchiveShape shape = archive_shape({.descriptors = "knee_angle", .ranges = "-1.5:0.25", .cells = 7});
  EXPECT_EQ(shape.ranges.at(0), (std::pair<double, double>{-1.5, 0.25}));
  EXPECT_EQ(shape.size(), 7u);
}

class MapElitesTest : public ::testing::Test {
 protected:
  std::filesystem::path root_ =
      std::filesystem::temp_directory_path() / ("bipedevo-map-elites-test-" + std::to_string(::getpid()));
  MasterConfig config_;

  void SetUp() override {
    std::filesystem::remove_all(root_);
    config_.ga.seed = 5;
    config_.evaluation = {.controller = Controller::kDecoupled, .steps = 300, .model = ModelConfig{}};
    config_.algorithm = "map-elites";
    config_.searches.of<MapElitesConfig>("map-elites") = {.descriptors = "duty_factor,knee_angle", .cells = 6,
                          .initial_batch = 24, .batch_size = 12, .batches = 4};
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path run(const std::string& name, int threads, MasterConfig config) {
    config.out = root_ / name;
    config.validate();
    ProgressBoard board;
    LocalEvaluator evaluator(threads);
    MapElitesRun map(config, board);
    map.run(evaluator);
    return config.out;
  }
};

TEST_F(MapElitesTest, TheArchiveDependsOnlyOnSeedAndConfigurationAndEveryEliteIsWhatItRecords) {
  const auto one = run("one", 1, config_);
  const auto three = run("three", 3, config_);
  for (const char* file : {"qd.csv", "archive.json", "best.json", "checkpoint.json", "config.json"}) {
    EXPECT_EQ(read_file(one / file), read_file(three / file)) << file;
  }
  const nlohmann::json archive = read_json_file(one / "archive.json");
  const auto& elites = archive.at("elites");
  ASSERT_GT(elites.size(), 1u);
  const std::string qd = read_file(one / "qd.csv");
  EXPECT_EQ(std::count(qd.begin(), qd.end(), '\n'), 1 + 5);  // header, the initial batch and 4 more
  EXPECT_THAT(qd, HasSubstr("\n4,72,"));                     // 24 + 4 x 12 evaluations
  // Each elite's file re-evaluates to its fitness and descriptors, and lies in its cell.
  const GridArchive map = GridArchive::from_json(archive_shape(config_.searches.of<MapElitesConfig>("map-elites")), elites);
  for (const auto& [cell, e] : map.elites()) {
    const std::filesystem::path file = one / "elites" / fmt::format("{:06d}.json", cell);
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EvaluationSettings settings = config_.evaluation;
    settings.descriptors = true;
    const EvaluationResult again = evaluate_genome(load_genome_file(file).genes, settings);
    EXPECT_EQ(again.fitness, e.result.fitness) << cell;
    EXPECT_EQ(map.cell_of(*again.descriptors), cell);
  }
  EXPECT_EQ(read_json_file(one / "best.json").at("fitness").get<double>(), map.best()->result.fitness);
}

TEST_F(MapElitesTest, AStoppedRunResumesToTheSameFilesAndMoreBatchesGoOn) {
  const auto whole = run("whole", 2, config_);
  MasterConfig first = config_;
  first.searches.of<MapElitesConfig>("map-elites").batches = 2;
  run("resumed", 2, first);
  MasterConfig rest = config_;
  rest.resume = true;
  run("resumed", 1, rest);
  for (const char* file : {"qd.csv", "archive.json", "best.json", "checkpoint.json"}) {
    EXPECT_EQ(read_file(whole / file), read_file(root_ / "resumed" / file)) << file;
  }
  MasterConfig changed = config_;
  changed.searches.of<MapElitesConfig>("map-elites").cells = 7;
  changed.resume = true;
  changed.out = whole;
  ProgressBoard board;
  EXPECT_THAT(error_of([&] { MapElitesRun again(changed, board); }), HasSubstr("another configuration or archive shape"));
}

TEST_F(MapElitesTest, TheConfigurationRefusesWhatMapElitesCannotDo) {
  auto error = [&](auto change) {
    MasterConfig c = config_;
    change(c);
    return error_of([&] { c.validate(); });
  };
  EXPECT_THAT(error([](MasterConfig& c) { c.islands = {.count = 3, .migrants = 0}; }), HasSubstr("moves nothing"));
  EXPECT_EQ(error([](MasterConfig& c) { c.islands.count = 3; }), "no error");  // islands exchanging elites
  EXPECT_THAT(error([](MasterConfig& c) { c.checkpoint_interval_s = 60; }),
              HasSubstr("cannot be used with --checkpoint-interval-s"));
  EXPECT_THAT(error([](MasterConfig& c) { c.searches.of<MapElitesConfig>("map-elites").descriptors = "gait"; }), HasSubstr("unknown gait descriptor"));
  EXPECT_THAT(error([](MasterConfig& c) { c.evaluation.model.evaluation_cutoff_factor = 2; }),
              HasSubstr("--evaluation-cutoff-factor"));
  EXPECT_EQ(error([](MasterConfig& c) { c.algorithm = "ga"; c.searches.of<MapElitesConfig>("map-elites").descriptors = "x"; }),
            "no error");  // the GA ignores MAP-Elites' settings
}

}  // namespace
}  // namespace bipedevo
