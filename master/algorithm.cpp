#include "master/algorithm.h"

#include <stdexcept>

namespace bipedevo {

void Algorithm::run(Evaluator& evaluator) {
  try {
    while (!done()) {
      const Batch& batch = ask();
      tell(evaluator.evaluate(batch.tasks, batch.settings), evaluator);
    }
    settle();
  } catch (...) {
    settle();  // the last completed batch's checkpoint on disk (or its write's error) first
    throw;
  }
  finish();
}

const AlgorithmKind& algorithm_kind(const std::string& name) {
  std::string names;
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    if (kind.name == name) return kind;
    names += (names.empty() ? "" : ", ") + kind.name;
  }
  throw std::invalid_argument("--algorithm must be one of " + names + ", got \"" + name + "\"");
}

}  // namespace bipedevo
