#include "common/sim/rhythm_generator.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "common/sim/controllers.h"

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

// The network of a leg of any number of joints (LegNetwork, its outputs sized at run time) is the
// rhythm generator's arithmetic: on a leg of three joints it steps to the same outputs, bit for bit,
// and on a leg of five it reads 6 inputs and drives 5 outputs from the same gene order.
TEST(LegNetwork, IsTheRhythmGeneratorForAnyNumberOfJoints) {
  const GenomeLayout three = layout_for(Controller::kContralateral);
  std::vector<double> genes(static_cast<std::size_t>(three.genes()));
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = std::round(100 * std::sin(1.7 * static_cast<double>(i))) / 100;
  const RhythmGeneratorWeights fixed_weights = RhythmGeneratorWeights::decode(genes, three, 0, 2.5);
  const LegNetworkWeights any_weights = LegNetworkWeights::decode(genes, three, 0, 2.5);
  RhythmGenerator fixed(fixed_weights);
  LegNetwork any(any_weights);
  RhythmGenerator::Hidden other = RhythmGenerator::Hidden::Constant(0.3);
  for (int step = 0; step < 200; ++step) {
    const std::array<double, 4> in{std::sin(0.1 * step), std::cos(0.07 * step), 0.5 * std::sin(0.03 * step), step % 40 < 20 ? 1.0 : -1.0};
    const RhythmGenerator::Outputs a = fixed.step(in, &other);
    const LegNetwork::Outputs b = any.step(in, &other);
    ASSERT_EQ(b.size(), 3);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a[k], b[k]) << "step " << step << ", output " << k;
    other = fixed.hidden();
  }
  const GenomeLayout five = layout_for(Controller::kDecoupled, 1, 5);
  EXPECT_EQ((std::array{five.inputs, five.outputs, five.network_weights(), five.initial_commands()}), (std::array{6, 5, 69, 10}));
  std::vector<double> more(static_cast<std::size_t>(five.genes()), 0.0);
  more[static_cast<std::size_t>(five.input_weights() + five.recurrent_weights() + 4 * 5 + 4)] = 0.5;  // output 4's B2
  LegNetworkWeights w = LegNetworkWeights::decode(more, five, 0, 1.0);
  LegNetwork net(w);
  const LegNetwork::Outputs o = net.step(std::array<double, 6>{});
  ASSERT_EQ(o.size(), 5);
  EXPECT_EQ(o[4], 2.0 / (1.0 + std::exp(-0.5)) - 1.0);
  EXPECT_EQ(o[3], 0.0);
}

TEST(GenomeLayout, GlobalSensingHas63WeightsAnd72Genes) {
  const GenomeLayout layout = layout_for(Controller::kGlobal);
  EXPECT_EQ(layout.weights(), 63);
  EXPECT_EQ(layout.genes(), 72);
  EXPECT_EQ(layout.morphology_offset(), 63);
  EXPECT_EQ(layout.initial_commands_offset(), 66);
}

TEST(GenomeLayout, ContralateralAdds16WeightsAndMonolithicIsPaulAndBongards) {
  const GenomeLayout contra = layout_for(Controller::kContralateral);
  EXPECT_EQ(contra.contralateral_weights(), 16);
  EXPECT_EQ(contra.weights(), 67);
  EXPECT_EQ(contra.genes(), 76);
  const GenomeLayout mono = layout_for(Controller::kMonolithic);
  EXPECT_EQ(mono.networks, 1);
  EXPECT_EQ(mono.input_weights(), 27);   // 3 hidden x (8 sensors + B1)
  EXPECT_EQ(mono.recurrent_weights(), 9);
  EXPECT_EQ(mono.output_weights(), 24);  // 6 outputs x (3 hidden + B2)
  EXPECT_EQ(mono.genes(), 69);
  for (std::size_t i = 0; i < controller_kinds().size(); ++i) {
    const Controller c{static_cast<int>(i)};
    EXPECT_EQ(controller_from_string(to_string(c)), c);
  }
  EXPECT_THROW(controller_from_string("cpg"), std::invalid_argument);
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
  const auto weights = RhythmGeneratorWeights::decode(genes, layout_for(Controller::kDecoupled), 0, 1.0);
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
  const auto w = RhythmGeneratorWeights::decode(genes, layout_for(Controller::kGlobal), 0, 2.0);
  EXPECT_DOUBLE_EQ(w.input(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(w.input(0, 7), 2.0 * 0.07);  // bias B1 of hidden 0 is gene 7 with 7 inputs
  EXPECT_DOUBLE_EQ(w.input(1, 0), 2.0 * 0.08);
  EXPECT_DOUBLE_EQ(w.recurrent(0, 0), 2.0 * 0.32);
  EXPECT_DOUBLE_EQ(w.output(0, 0), 2.0 * 0.48);
  EXPECT_DOUBLE_EQ(w.output(2, 4), 2.0 * 0.62);  // bias B2 of the knee output: the last weight
}

// The contralateral term: hidden j also sees the other leg's previous hidden outputs.
TEST(RhythmGenerator, ContralateralWeightsFeedTheOtherLegsPreviousHiddenLayer) {
  std::vector<double> genes(76, 0.0);
  genes[0 * 5 + 3] = 0.6;             // hidden 0 <- foot contact
  genes[20 + 16 + 1 * 4 + 0] = -0.8;  // hidden 1 <- the other leg's hidden 0
  genes[52 + 1 * 5 + 1] = 1.0;        // output 1 (hip pitch) <- hidden 1
  const auto weights = RhythmGeneratorWeights::decode(genes, layout_for(Controller::kContralateral), 0, 1.0);
  RhythmGenerator left(weights), right(weights);
  auto f = neuron_output;
  const std::array<double, 4> touching{0, 0, 0, 1.0}, lifted{0, 0, 0, -1.0};
  // Step 1: both see the other's zero hidden layer.
  const RhythmGenerator::Hidden l0 = left.hidden(), r0 = right.hidden();
  left.step(touching, &r0);
  right.step(lifted, &l0);
  EXPECT_DOUBLE_EQ(left.hidden()[0], f(0.6));
  EXPECT_DOUBLE_EQ(right.hidden()[0], f(-0.6));
  EXPECT_DOUBLE_EQ(left.hidden()[1], 0.0);
  // Step 2: hidden 1 of each is driven by the other's hidden 0 of step 1.
  const RhythmGenerator::Hidden l1 = left.hidden(), r1 = right.hidden();
  const auto out = left.step(touching, &r1);
  right.step(lifted, &l1);
  EXPECT_DOUBLE_EQ(left.hidden()[1], f(-0.8 * f(-0.6)));
  EXPECT_DOUBLE_EQ(right.hidden()[1], f(-0.8 * f(0.6)));
  EXPECT_DOUBLE_EQ(out[1], f(left.hidden()[1]));
  // A decoupled network must not be given the other leg, a contralateral one must.
  EXPECT_THROW(left.step(touching), std::invalid_argument);
  const auto decoupled = RhythmGeneratorWeights::decode(std::vector<double>(60, 0.0), layout_for(Controller::kDecoupled), 0, 1.0);
  RhythmGenerator alone(decoupled);
  EXPECT_THROW(alone.step(touching, &r1), std::invalid_argument);
}

TEST(MonolithicNetwork, MapsEightSensorsThroughThreeHiddenToSixOutputs) {
  std::vector<double> genes(69, 0.0);
  genes[2 * 9 + 7] = 0.5;       // hidden 2 <- right foot contact (sensor 7)
  genes[2 * 9 + 8] = 0.1;       // hidden 2 bias B1
  genes[36 + 5 * 4 + 2] = 1.0;  // output 5 (right knee) <- hidden 2
  genes[36 + 0 * 4 + 3] = 0.3;  // output 0 (left hip roll) bias B2
  const auto weights = MonolithicWeights::decode(genes, layout_for(Controller::kMonolithic), 0, 1.0);
  MonolithicNetwork net(weights);
  const std::array<double, 8> in{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, -1.0, 1.0};
  const auto out = net.step(in);
  auto f = neuron_output;
  EXPECT_DOUBLE_EQ(out[5], f(f(0.5 + 0.1)));
  EXPECT_DOUBLE_EQ(out[0], f(0.3));
  EXPECT_DOUBLE_EQ(out[3], 0.0);
  EXPECT_THROW(RhythmGeneratorWeights::decode(genes, layout_for(Controller::kMonolithic), 0, 1.0), std::logic_error);
}

}  // namespace
}  // namespace bipedevo
