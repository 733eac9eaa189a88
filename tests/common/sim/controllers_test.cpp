// The registry of controller kinds, and the Matsuoka kind registered in it.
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

const Controller kMatsuoka = controller_from_string("matsuoka");

// Every kind is found by its name, lays out a genome on the biped, and drives it the same way
// twice; the paper's kinds keep their places and their lengths; a wrong name lists them all.
TEST(Controllers, EveryKindIsRegisteredByNameAndDrivesAGenomeDeterministically) {
  ASSERT_GE(controller_kinds().size(), 5u);
  EXPECT_EQ(to_string(Controller::kDecoupled), "decoupled");
  EXPECT_EQ(to_string(Controller::kMonolithic), "monolithic");
  EXPECT_EQ(layout_for(Controller::kDecoupled).genes(), 60);
  EXPECT_EQ(layout_for(Controller::kGlobal).genes(), 72);
  EXPECT_EQ(layout_for(Controller::kContralateral).genes(), 76);
  EXPECT_EQ(layout_for(Controller::kMonolithic).genes(), 69);
  EXPECT_EQ(layout_for(kMatsuoka).genes(), 42);  // 33 oscillator genes + 3 morphology + 6 initial commands
  EXPECT_EQ(layout_for(kMatsuoka, 2).genes(), 2 * 33 + 3 + 12);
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
              HasSubstr("controller must be \"decoupled\", \"global\", \"contralateral\", \"monolithic\" or \"matsuoka\", got \"cpg\""));
}

// One joint's Matsuoka oscillator without feedback or coupling oscillates on its own: with
// mutual inhibition w = 2.5 and adaptation beta = 2.5 at tau' = 5 tau (inside Matsuoka's
// oscillation condition 1 + tau / tau' < w < 1 + beta), every joint's command keeps changing sign
// through the walk, the left leg's and the right leg's alike.
TEST(Controllers, AMatsuokaOscillatorWithoutFeedbackOscillatesByItself) {
  std::vector<double> genes(static_cast<std::size_t>(layout_for(kMatsuoka).genes()), 0.0);
  for (int j = 0; j < 3; ++j) {
    double* g = &genes[static_cast<std::size_t>(11 * j)];
    g[0] = -0.5;                 // tau 0.14 s
    g[1] = 2 * (4.0 / 9) - 1;    // tau' / tau = 5
    g[2] = 0.0;                  // beta 2.5
    g[3] = 0.0;                  // w 2.5
    g[4] = 0.0;                  // s 1
    g[5] = g[6] = g[7] = g[8] = 0.0;  // no feedback, no coupling
    g[9] = 0.0;                  // gain 1
    g[10] = 0.0;                 // bias 0
  }
  ModelConfig config;
  config.stop_fell = config.stop_twisted = config.stop_running = false;
  Recorder trace;
  evaluate_genome(genes, {.controller = kMatsuoka, .steps = 2000, .model = config}, &trace);
  for (int leg = 0; leg < 2; ++leg) {
    for (int joint = 0; joint < 3; ++joint) {
      int changes = 0;
      for (std::size_t i = 1000; i < trace.rows.size(); ++i) {
        const double was = trace.rows[i - 1].motor[leg][joint], now = trace.rows[i].motor[leg][joint];
        if ((was < 0) != (now < 0)) ++changes;
      }
      // Over the last 4 s at a period of about a second: several cycles, not a settled output.
      EXPECT_GE(changes, 4) << "leg " << leg << " joint " << joint;
    }
  }
}

}  // namespace
}  // namespace bipedevo
