// The body can walk at all, under open-loop rocking and scissor commands.
#include <gtest/gtest.h>

#include "common/sim/evaluation.h"
#include "tests/common/sim/sim_test_support.h"
#include "tools/open_loop.h"

namespace bipedevo {
namespace {

using namespace testing_support;

// Pattern 11 of build/tools/bipedevo-open-loop-search (seed 1, default settings): 6.8 ul, 25
// alternations in 2000 steps. (54 of its 600 patterns walk; the sensitivity to the last digits is
// the chaos of a walking body, so the values are kept exact.)
TEST(Biped, CanWalkOpenLoopWithAlternatingSingleSupport) {
  const BipedModel model = BipedModel::build(ModelConfig{}, kMidMorphology);
  OpenLoopSource walk(OpenLoopPattern{.frequency_hz = 1.5450064628192683,
                                      .roll_amplitude_rad = 0.15962396280124566,
                                      .pitch_amplitude_rad = 0.43044104647497367,
                                      .pitch_phase_rad = -1.5010519960287867,
                                      .knee_rad = -0.230695373516081},
                      model.config.time_step_s);
  ContactCounter contacts;
  const EvaluationResult result = simulate(model, walk, 2000, &contacts);
  EXPECT_EQ(result.stop, StopReason::kCompleted);
  EXPECT_GE(contacts.single_support_alternations, 20);
  EXPECT_GT(result.fitness, 3.0);
}

}  // namespace
}  // namespace bipedevo
