#include "common/rhythm_generator.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

TEST(GenomeLayout, DecoupledHas51WeightsAnd60Genes) {
  const GenomeLayout layout = layout_for(Controller::kDecoupled);
  EXPECT_EQ(layout.input_weights(), 20);
  EXPECT_EQ(layout.recurrent_weights(), 16);
  EXPECT_EQ(layout.output_weights(), 15);
  EXPECT_EQ(layout.weights(), 51);
  EXPECT_EQ(layout.genes(), 60);
}

TEST(GenomeLayout, GlobalSensingHas63WeightsAnd72Genes) {
  const GenomeLayout layout = layout_for(Controller::kGlobal);
  EXPECT_EQ(layout.weights(), 63);
  EXPECT_EQ(layout.genes(), 72);
  EXPECT_EQ(layout.morphology_offset(), 63);
  EXPECT_EQ(layout.initial_commands_offset(), 66);
}

TEST(NeuronOutput, IsEquationThree) {
  EXPECT_DOUBLE_EQ(neuron_output(0.0), 0.0);
  EXPECT_DOUBLE_EQ(neuron_output(1.0), 2.0 / (1.0 + std::exp(-1.0)) - 1.0);
  EXPECT_NEAR(neuron_output(50.0), 1.0, 1e-12);
  EXPECT_NEAR(neuron_output(-50.0), -1.0, 1e-12);
}

// Hand computation of two steps of a network whose weights are chosen so each term is visible.
TEST(RhythmGenerator, MatchesAHandComputedTwoStepUpdate) {
  std::vector<double> genes(60, 0.0);
  // Hidden 0: input 0 weight 0.5, bias B1 weight 0.1, recurrent from hidden 0 weight -0.3.
  genes[0 * 5 + 0] = 0.5;
  genes[0 * 5 + 4] = 0.1;
  genes[20 + 0 * 4 + 0] = -0.3;
  // Hidden 1: input 3 (foot contact) weight 0.2.
  genes[1 * 5 + 3] = 0.2;
  // Output 0 (hip roll): hidden 0 weight 1.0, B2 0.25; output 2 (knee): hidden 1 weight -0.7.
  genes[36 + 0 * 5 + 0] = 1.0;
  genes[36 + 0 * 5 + 4] = 0.25;
  genes[36 + 2 * 5 + 1] = -0.7;
  const auto weights = RhythmGeneratorWeights::decode(genes, Controller::kDecoupled, 1.0);
  RhythmGenerator net(weights);

  const std::array<double, 4> in{0.4, -0.2, 0.9, 1.0};
  auto f = neuron_output;
  const double h0 = f(0.5 * 0.4 + 0.1);
  const double h1 = f(0.2 * 1.0);
  auto out = net.step(in);
  EXPECT_DOUBLE_EQ(out[0], f(h0 + 0.25));
  EXPECT_DOUBLE_EQ(out[1], f(0.0));
  EXPECT_DOUBLE_EQ(out[2], f(-0.7 * h1));

  // Second step: hidden 0 now also sees its own previous output through -0.3.
  const double h0b = f(0.5 * 0.4 + 0.1 - 0.3 * h0);
  out = net.step(in);
  EXPECT_DOUBLE_EQ(net.hidden()[0], h0b);
  EXPECT_DOUBLE_EQ(out[0], f(h0b + 0.25));
}

TEST(RhythmGenerator, WeightScaleMultipliesEveryWeight) {
  std::vector<double> genes(72);
  std::iota(genes.begin(), genes.end(), 0.0);
  for (double& g : genes) g = g / 100.0;
  const auto w = RhythmGeneratorWeights::decode(genes, Controller::kGlobal, 2.0);
  EXPECT_DOUBLE_EQ(w.input(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(w.input(0, 7), 2.0 * 0.07);  // bias B1 of hidden 0 is gene 7 with 7 inputs
  EXPECT_DOUBLE_EQ(w.input(1, 0), 2.0 * 0.08);
  EXPECT_DOUBLE_EQ(w.recurrent(0, 0), 2.0 * 0.32);
  EXPECT_DOUBLE_EQ(w.output(0, 0), 2.0 * 0.48);
  EXPECT_DOUBLE_EQ(w.output(2, 4), 2.0 * 0.62);  // bias B2 of the knee output: the last weight
}

}  // namespace
}  // namespace bipedevo
