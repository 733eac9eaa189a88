// The in-process evaluator.
#include "master/local_evaluator.h"

#include <gtest/gtest.h>

#include "master/ga.h"

namespace bipedevo {
namespace {

TEST(LocalEvaluator, ScoresInTaskOrderWhateverTheThreadCount) {
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 300, .model = ModelConfig{}};
  Random random(21);
  std::uint64_t next_id = 0;
  const auto population = random_population(16, 60, random, next_id);
  std::vector<EvaluationTask> tasks;
  for (const auto& individual : population) tasks.push_back({.genome_id = individual.id, .genes = individual.genes});
  LocalEvaluator one(1), three(3);
  const auto a = one.evaluate(tasks, settings);
  const auto b = three.evaluate(tasks, settings);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness);
    EXPECT_EQ(a[i].steps, b[i].steps);
  }
  EXPECT_EQ(three.counters().evaluations_done, 16u);
}

}  // namespace
}  // namespace bipedevo
