// Result verification (--verify-fraction): which genomes get a second opinion from another
// worker, whether two opinions agree, and, when they differ, the master's own evaluation as the
// referee. Evaluations are deterministic, so any difference proves a worker wrong.
#pragma once

#include <cstdint>
#include <span>

#include "common/sim/evaluation.h"
#include "master/evaluator.h"

namespace bipedevo {

// Bit for bit: the same steps, stop and fitness bytes.
[[nodiscard]] bool identical(const EvaluationResult& a, const EvaluationResult& b);

class Verifier {
 public:
  // `fraction` of the genomes (0: none, 1: all), chosen by their id and `salt`, never by timing.
  Verifier(double fraction, std::uint64_t salt);

  [[nodiscard]] bool sampled(std::uint64_t genome_id) const;

  struct Verdict {
    EvaluationResult truth;
    bool first_wrong = false;
    bool second_wrong = false;
  };
  // Two opinions that differ: the master evaluates the genome itself and says who was wrong.
  [[nodiscard]] Verdict referee(std::span<const double> genes, const EvaluationSettings& settings,
                                const EvaluationResult& first, const EvaluationResult& second) const;

 private:
  double fraction_;
  std::uint64_t salt_;
};

}  // namespace bipedevo
