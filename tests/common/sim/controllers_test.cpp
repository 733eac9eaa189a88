// The registry of controller kinds.
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/sim/controllers.h"
#include "tests/common/sim/sim_test_support.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using namespace testing_support;
using ::testing::HasSubstr;

// Every kind is found by its name, lays out a genome on the biped, and drives it the same way
// twice; the paper's kinds keep their places and their lengths; a wrong name lists them all.
TEST(Controllers, EveryKindIsRegisteredByNameAndDrivesAGenomeDeterministically) {
  ASSERT_GE(controller_kinds().size(), 4u);
  EXPECT_EQ(to_string(Controller::kDecoupled), "decoupled");
  EXPECT_EQ(to_string(Controller::kMonolithic), "monolithic");
  EXPECT_EQ(layout_for(Controller::kDecoupled).genes(), 60);
  EXPECT_EQ(layout_for(Controller::kGlobal).genes(), 72);
  EXPECT_EQ(layout_for(Controller::kContralateral).genes(), 76);
  EXPECT_EQ(layout_for(Controller::kMonolithic).genes(), 69);
  for (std::size_t i = 0; i < controller_kinds().size(); ++i) {
    const Controller kind{static_cast<int>(i)};
    EXPECT_EQ(controller_from_string(to_string(kind)), kind);
    const std::vector<double> genes = test_genome(static_cast<std::size_t>(layout_for(kind).genes()));
    const EvaluationSettings settings{.controller = kind, .steps = 300};
    const EvaluationResult a = evaluate_genome(genes, settings), b = evaluate_genome(genes, settings);
    EXPECT_EQ(a.fitness, b.fitness) << to_string(kind);
    EXPECT_EQ(a.steps, b.steps) << to_string(kind);
  }
  EXPECT_THAT(error_of([] { controller_from_string("cpg"); }),
              HasSubstr("controller must be \"decoupled\", \"global\", \"contralateral\" or \"monolithic\", got \"cpg\""));
}

}  // namespace
}  // namespace bipedevo
