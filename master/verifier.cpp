#include "master/verifier.h"

#include <cstring>

#include "common/util/digest.h"

namespace bipedevo {

bool identical(const EvaluationResult& a, const EvaluationResult& b) {
  return a.steps == b.steps && a.stop == b.stop && std::memcmp(&a.fitness, &b.fitness, sizeof(double)) == 0;
}

Verifier::Verifier(double fraction, std::uint64_t salt) : fraction_(fraction), salt_(salt) {}

bool Verifier::sampled(std::uint64_t genome_id) const {
  if (fraction_ <= 0) return false;
  if (fraction_ >= 1) return true;
  // splitmix64 of the id and salt: a fixed pseudo-random share of the genomes.
  std::uint64_t state = genome_id + salt_ * 0x9e3779b97f4a7c15ull;
  return unit_interval(splitmix64(state)) < fraction_;
}

Verifier::Verdict Verifier::referee(std::span<const double> genes, const EvaluationSettings& settings,
                                    const EvaluationResult& first, const EvaluationResult& second) const {
  const EvaluationResult truth = evaluate_genome(genes, settings);
  return Verdict{.truth = truth, .first_wrong = !identical(first, truth), .second_wrong = !identical(second, truth)};
}

}  // namespace bipedevo
