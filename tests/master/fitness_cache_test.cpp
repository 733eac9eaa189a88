#include "master/fitness_cache.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/sim/genome.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

class FitnessCacheTest : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("bipedevo-cache-test-" + std::to_string(::getpid()));
  std::filesystem::path path_ = dir_ / "fitness-cache.bin";
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static std::vector<double> genome(double first) {
    std::vector<double> genes(4, 0.25);
    genes[0] = round_gene(first);
    return genes;
  }
  static EvaluationResult result(double fitness) {
    return EvaluationResult{.fitness = fitness, .steps = 321, .stop = StopReason::kTwisted};
  }
};

TEST_F(FitnessCacheTest, AnswersAnExactCopyAndNothingElse) {
  FitnessCache cache(path_, 4);
  cache.insert(genome(0.5), result(3.25));
  const auto hit = cache.find(genome(0.5));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->fitness, 3.25);
  EXPECT_EQ(hit->steps, 321);
  EXPECT_EQ(hit->stop, StopReason::kTwisted);
  EXPECT_FALSE(cache.find(genome(0.51)).has_value());
  EXPECT_FALSE(cache.find(genome(-0.5)).has_value());
  // A gene that is not the exact double of a hundredth is never keyed (nor mistaken for one).
  std::vector<double> almost = genome(0.5);
  almost[0] = 0.5 + 1e-12;
  EXPECT_FALSE(cache.find(almost).has_value());
  cache.insert(almost, result(9));
  EXPECT_EQ(cache.size(), 1u);
}

TEST_F(FitnessCacheTest, ResumesAtTheCheckpointsMarkAndDropsWhatCameAfter) {
  FitnessCache::Mark mark;
  {
    FitnessCache cache(path_, 4);
    cache.insert(genome(0.1), result(1));
    cache.insert(genome(0.2), result(2));
    mark = cache.flush();
    EXPECT_EQ(mark.entries, 2u);
    cache.insert(genome(0.3), result(3));  // an interrupted generation's entry
    cache.flush();
  }
  FitnessCache resumed(path_, 4, mark);
  EXPECT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed.find(genome(0.2))->fitness, 2);
  EXPECT_FALSE(resumed.find(genome(0.3)).has_value());
  resumed.insert(genome(0.4), result(4));
  const FitnessCache::Mark later = resumed.flush();
  EXPECT_EQ(later.entries, 3u);
  FitnessCache again(path_, 4, later);
  EXPECT_EQ(again.find(genome(0.4))->fitness, 4);
}

TEST_F(FitnessCacheTest, SealedEntriesAppendedLaterResumeLikeFlushedOnes) {
  FitnessCache::Mark mark;
  {
    FitnessCache cache(path_, 4);
    cache.insert(genome(0.1), result(1));
    const FitnessCache::Sealed first = cache.seal();
    EXPECT_EQ(first.mark.entries, 1u);
    // The cache goes on while the sealed entries wait for the writer.
    cache.insert(genome(0.2), result(2));
    EXPECT_EQ(cache.find(genome(0.1))->fitness, 1);
    const FitnessCache::Sealed second = cache.seal();
    EXPECT_EQ(second.mark.entries, 2u);
    cache.append(first.entries);
    cache.append(second.entries);
    mark = second.mark;
    EXPECT_TRUE(cache.seal().entries.empty());
  }
  FitnessCache resumed(path_, 4, mark);
  EXPECT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed.find(genome(0.2))->fitness, 2);
}

TEST_F(FitnessCacheTest, RefusesACorruptTruncatedOrMissingFile) {
  FitnessCache::Mark mark;
  {
    FitnessCache cache(path_, 4);
    cache.insert(genome(0.1), result(1));
    cache.insert(genome(0.2), result(2));
    mark = cache.flush();
  }
  {
    std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(-3, std::ios::end);
    file.put('\x7f');
  }
  EXPECT_THAT([&] { FitnessCache c(path_, 4, mark); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("digest mismatch")));
  std::filesystem::resize_file(path_, std::filesystem::file_size(path_) - 5);
  EXPECT_THAT([&] { FitnessCache c(path_, 4, mark); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("truncated")));
  std::filesystem::remove(path_);
  EXPECT_THAT([&] { FitnessCache c(path_, 4, mark); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("missing")));
}

}  // namespace
}  // namespace bipedevo
