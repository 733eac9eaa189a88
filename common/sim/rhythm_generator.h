// The controllers' recurrent networks (Sec. 3, Fig. 2-3): sensory inputs + bias B1 -> fully
// recurrent hidden neurons + bias B2 -> motor outputs.
//  - RhythmGenerator (4 hidden, 3 outputs: hip roll, hip pitch, knee): one leg's network. Both
//    legs run one instance each of the same weights; for the contralateral controller each
//    hidden layer is also fed by the other leg's (previous step), otherwise nothing links them.
//  - LegNetwork (4 hidden, as many outputs as the leg has joints): the same for a leg of other
//    than three joints (O = Eigen::Dynamic: its output rows are the layout's).
//  - MonolithicNetwork (3 hidden, 6 outputs): Paul & Bongard (2001)'s one network for the body.
#pragma once

#include <span>

#include <Eigen/Core>

#include "common/sim/genome.h"

namespace bipedevo {

// One network's weights, decoded once per genome.
template <int H, int O>
struct NetworkWeights {
  Eigen::Matrix<double, H, Eigen::Dynamic> input;  // H x (n + 1), last column B1
  Eigen::Matrix<double, H, H> recurrent;
  Eigen::Matrix<double, H, H> contralateral = Eigen::Matrix<double, H, H>::Zero();  // from the other leg
  bool has_contralateral = false;
  Eigen::Matrix<double, O, H + 1> output;  // last column B2

  // Reads weight block `set` (0 for the paper's biped) of a validated genome of `layout` (see
  // genome.h for the order), times scale. Throws std::logic_error if the layout's network is not H x O
  // (any number of outputs for O = Eigen::Dynamic).
  static NetworkWeights decode(std::span<const double> genes, const GenomeLayout& layout, int set, double scale);
};

// Eq. (3): O = 2 / (1 + exp(-a)) - 1.
[[nodiscard]] double neuron_output(double activation);

template <int H, int O>
class RecurrentNetwork {
 public:
  using Outputs = Eigen::Matrix<double, O, 1>;
  using Hidden = Eigen::Matrix<double, H, 1>;

  explicit RecurrentNetwork(const NetworkWeights<H, O>& weights);

  // One network update, Eq. (2)-(3): hidden from this step's inputs and the previous step's
  // hidden outputs (and, with contralateral weights, the other leg's previous hidden outputs);
  // motor outputs in [-1, 1] from the new hidden outputs.
  Outputs step(std::span<const double> inputs, const Hidden* other = nullptr);

  [[nodiscard]] const Hidden& hidden() const { return hidden_; }

 private:
  const NetworkWeights<H, O>* weights_;
  Eigen::VectorXd input_with_bias_;
  Hidden hidden_ = Hidden::Zero();
};

using RhythmGeneratorWeights = NetworkWeights<4, 3>;
using RhythmGenerator = RecurrentNetwork<4, 3>;
using LegNetworkWeights = NetworkWeights<4, Eigen::Dynamic>;
using LegNetwork = RecurrentNetwork<4, Eigen::Dynamic>;
using MonolithicWeights = NetworkWeights<3, 6>;
using MonolithicNetwork = RecurrentNetwork<3, 6>;

extern template struct NetworkWeights<4, 3>;
extern template struct NetworkWeights<4, Eigen::Dynamic>;
extern template struct NetworkWeights<3, 6>;
extern template class RecurrentNetwork<4, 3>;
extern template class RecurrentNetwork<4, Eigen::Dynamic>;
extern template class RecurrentNetwork<3, 6>;

}  // namespace bipedevo
