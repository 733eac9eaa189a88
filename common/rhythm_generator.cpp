#include "common/rhythm_generator.h"

#include <cmath>
#include <stdexcept>

namespace bipedevo {

double neuron_output(double activation) { return 2.0 / (1.0 + std::exp(-activation)) - 1.0; }

RhythmGeneratorWeights RhythmGeneratorWeights::decode(std::span<const double> genes, Controller controller,
                                                      double scale) {
  const GenomeLayout layout = layout_for(controller);
  constexpr int kHidden = GenomeLayout::kHidden;
  RhythmGeneratorWeights w;
  w.input.resize(kHidden, layout.inputs + 1);
  std::size_t g = 0;
  // Row j of each block is neuron j's incoming weights, in the documented order.
  for (int j = 0; j < kHidden; ++j) {
    for (int i = 0; i <= layout.inputs; ++i) w.input(j, i) = scale * genes[g++];
  }
  for (int j = 0; j < kHidden; ++j) {
    for (int i = 0; i < kHidden; ++i) w.recurrent(j, i) = scale * genes[g++];
  }
  for (int k = 0; k < GenomeLayout::kOutputs; ++k) {
    for (int i = 0; i <= kHidden; ++i) w.output(k, i) = scale * genes[g++];
  }
  if (static_cast<int>(g) != layout.weights()) throw std::logic_error("rhythm generator weight count mismatch");
  return w;
}

RhythmGenerator::RhythmGenerator(const RhythmGeneratorWeights& weights)
    : weights_(&weights), input_with_bias_(Eigen::VectorXd::Zero(weights.input.cols())) {}

RhythmGenerator::Outputs RhythmGenerator::step(std::span<const double> inputs) {
  const auto n = input_with_bias_.size() - 1;
  if (static_cast<Eigen::Index>(inputs.size()) != n) throw std::invalid_argument("rhythm generator input size mismatch");
  for (Eigen::Index i = 0; i < n; ++i) input_with_bias_[i] = inputs[static_cast<std::size_t>(i)];
  input_with_bias_[n] = 1.0;  // bias B1
  // Eq. (2): this step's inputs and the previous step's hidden outputs.
  const Hidden activation = weights_->input * input_with_bias_ + weights_->recurrent * hidden_;
  hidden_ = activation.unaryExpr(&neuron_output);
  Eigen::Matrix<double, GenomeLayout::kHidden + 1, 1> hidden_with_bias;
  hidden_with_bias << hidden_, 1.0;  // bias B2
  return (weights_->output * hidden_with_bias).unaryExpr(&neuron_output);
}

}  // namespace bipedevo
