// A run's output folder: written on the writer thread, reported once on disk, and a write that
// fails ends the run with its reason.
#include "master/evolution.h"

#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "master/local_evaluator.h"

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
  LocalEvaluator evaluator(config_.evaluation, 1);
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
  LocalEvaluator evaluator(config_.evaluation, 1);
  EXPECT_THAT([&] { evolution.run(evaluator); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  AllOf(HasSubstr("generations/0000.json.tmp"), HasSubstr("cannot create"))));
  const std::lock_guard lock(board_.mutex);
  EXPECT_TRUE(board_.history.empty());  // nothing reported that is not on disk
  EXPECT_FALSE(std::filesystem::exists(out_ / "checkpoint.json"));
}

}  // namespace
}  // namespace bipedevo
