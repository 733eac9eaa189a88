// One leg's neural rhythm generator (Sec. 3, Fig. 2-3): sensory inputs + bias B1 -> 4 fully
// recurrent hidden neurons + bias B2 -> 3 motor outputs (hip roll, hip pitch, knee).
// Both legs run one instance each of the same weights: no connection between them.
#pragma once

#include <span>

#include <Eigen/Core>

#include "common/genome.h"

namespace bipedevo {

// The weights shared by both legs, decoded once per genome.
struct RhythmGeneratorWeights {
  Eigen::Matrix<double, GenomeLayout::kHidden, Eigen::Dynamic> input;  // 4 x (n + 1), last column B1
  Eigen::Matrix<double, GenomeLayout::kHidden, GenomeLayout::kHidden> recurrent;
  Eigen::Matrix<double, GenomeLayout::kOutputs, GenomeLayout::kHidden + 1> output;  // last column B2

  // Reads the weight block of a validated genome (see genome.h for the order), times scale.
  static RhythmGeneratorWeights decode(std::span<const double> genes, Controller controller, double scale);
};

// Eq. (3): O = 2 / (1 + exp(-a)) - 1.
[[nodiscard]] double neuron_output(double activation);

class RhythmGenerator {
 public:
  using Outputs = Eigen::Matrix<double, GenomeLayout::kOutputs, 1>;
  using Hidden = Eigen::Matrix<double, GenomeLayout::kHidden, 1>;

  explicit RhythmGenerator(const RhythmGeneratorWeights& weights);

  // One network update, Eq. (2)-(3): hidden from this step's inputs and the previous step's
  // hidden outputs; motor outputs in [-1, 1] from the new hidden outputs.
  Outputs step(std::span<const double> inputs);

  [[nodiscard]] const Hidden& hidden() const { return hidden_; }

 private:
  const RhythmGeneratorWeights* weights_;
  Eigen::VectorXd input_with_bias_;
  Hidden hidden_ = Hidden::Zero();
};

}  // namespace bipedevo
