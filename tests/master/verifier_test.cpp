#include "master/verifier.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

TEST(Verifier, SamplesAFixedShareByGenomeIdOnly) {
  const Verifier none(0, 1), all(1, 1), some(0.25, 1), again(0.25, 1);
  int sampled = 0;
  for (std::uint64_t id = 0; id < 4000; ++id) {
    EXPECT_FALSE(none.sampled(id));
    EXPECT_TRUE(all.sampled(id));
    EXPECT_EQ(some.sampled(id), again.sampled(id));
    sampled += some.sampled(id) ? 1 : 0;
  }
  EXPECT_NEAR(sampled, 1000, 100);
}

TEST(Verifier, IdenticalMeansBitForBit) {
  const EvaluationResult a{.fitness = 1.0, .steps = 10, .stop = StopReason::kFell};
  EvaluationResult b = a;
  EXPECT_TRUE(identical(a, b));
  b.fitness = std::nextafter(1.0, 2.0);
  EXPECT_FALSE(identical(a, b));
  b = a;
  b.stop = StopReason::kRunning;
  EXPECT_FALSE(identical(a, b));
  b = a;
  b.steps = 11;
  EXPECT_FALSE(identical(a, b));
}

TEST(Verifier, TheRefereeSaysWhichOpinionIsWrong) {
  const EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 200, .model = ModelConfig{}};
  const Verifier verifier(0.5, 1);
  const std::vector<double> genes(60, 0.1);
  const EvaluationResult truth = evaluate_genome(genes, settings);
  EvaluationResult lie = truth;
  lie.fitness += 1;
  const Verifier::Verdict first_lied = verifier.referee(genes, settings, lie, truth);
  EXPECT_TRUE(first_lied.first_wrong);
  EXPECT_FALSE(first_lied.second_wrong);
  EXPECT_TRUE(identical(first_lied.truth, truth));
  const Verifier::Verdict both = verifier.referee(genes, settings, lie, lie);
  EXPECT_TRUE(both.first_wrong && both.second_wrong);
}

}  // namespace
}  // namespace bipedevo
