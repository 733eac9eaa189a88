#include "master/evaluator.h"

#include <algorithm>

namespace bipedevo {

void EvaluationTimes::add(double seconds) {
  ++count;
  sum += seconds;
  const auto bucket = std::lower_bound(kBounds.begin(), kBounds.end(), seconds);
  if (bucket == kBounds.end()) {
    ++over;
  } else {
    ++buckets[static_cast<std::size_t>(bucket - kBounds.begin())];
  }
}

}  // namespace bipedevo
