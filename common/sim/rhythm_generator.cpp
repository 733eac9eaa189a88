#include "common/sim/rhythm_generator.h"

#include <cmath>
#include <stdexcept>

namespace bipedevo {

double neuron_output(double activation) { return 2.0 / (1.0 + std::exp(-activation)) - 1.0; }

template <int H, int O>
NetworkWeights<H, O> NetworkWeights<H, O>::decode(std::span<const double> genes, const GenomeLayout& layout, int set,
                                                  double scale) {
  if (layout.hidden != H || (O != Eigen::Dynamic && layout.outputs != O) || set < 0 || set >= layout.weight_sets()) {
    throw std::logic_error("a genome layout that does not use this network size or weight block");
  }
  NetworkWeights w;
  w.input.resize(H, layout.inputs + 1);
  if constexpr (O == Eigen::Dynamic) w.output.resize(layout.outputs, H + 1);
  const std::size_t first = static_cast<std::size_t>(set * layout.network_weights());
  std::size_t g = first;
  // Row j of each block is neuron j's incoming weights, in the documented order.
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i <= layout.inputs; ++i) w.input(j, i) = scale * genes[g++];
  }
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i < H; ++i) w.recurrent(j, i) = scale * genes[g++];
  }
  if (layout.contralateral) {
    w.has_contralateral = true;
    for (int j = 0; j < H; ++j) {
      for (int i = 0; i < H; ++i) w.contralateral(j, i) = scale * genes[g++];
    }
  }
  for (int k = 0; k < layout.outputs; ++k) {
    for (int i = 0; i <= H; ++i) w.output(k, i) = scale * genes[g++];
  }
  if (static_cast<int>(g - first) != layout.network_weights()) throw std::logic_error("network weight count mismatch");
  return w;
}

template <int H, int O>
RecurrentNetwork<H, O>::RecurrentNetwork(const NetworkWeights<H, O>& weights)
    : weights_(&weights), input_with_bias_(Eigen::VectorXd::Zero(weights.input.cols())) {}

template <int H, int O>
typename RecurrentNetwork<H, O>::Outputs RecurrentNetwork<H, O>::step(std::span<const double> inputs,
                                                                      const Hidden* other) {
  const auto n = input_with_bias_.size() - 1;
  if (static_cast<Eigen::Index>(inputs.size()) != n) throw std::invalid_argument("network input size mismatch");
  if ((other != nullptr) != weights_->has_contralateral) {
    throw std::invalid_argument("the other legs' hidden layer is given exactly to contralateral networks");
  }
  for (Eigen::Index i = 0; i < n; ++i) input_with_bias_[i] = inputs[static_cast<std::size_t>(i)];
  input_with_bias_[n] = 1.0;  // bias B1
  // Eq. (2): this step's inputs and the previous step's hidden outputs.
  Hidden activation = weights_->input * input_with_bias_ + weights_->recurrent * hidden_;
  if (other != nullptr) activation += weights_->contralateral * *other;
  hidden_ = activation.unaryExpr(&neuron_output);
  Eigen::Matrix<double, H + 1, 1> hidden_with_bias;
  hidden_with_bias << hidden_, 1.0;  // bias B2
  return (weights_->output * hidden_with_bias).unaryExpr(&neuron_output);
}

template struct NetworkWeights<4, 3>;
template struct NetworkWeights<4, Eigen::Dynamic>;
template struct NetworkWeights<3, 6>;
template class RecurrentNetwork<4, 3>;
template class RecurrentNetwork<4, Eigen::Dynamic>;
template class RecurrentNetwork<3, 6>;

}  // namespace bipedevo
