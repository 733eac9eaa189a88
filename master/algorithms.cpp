// The registry of what --algorithm names: one line per kind of run.
#include "master/algorithm.h"

namespace bipedevo {

AlgorithmKind ga_kind();          // master/islands.cpp: the paper's GA, islands of it
AlgorithmKind map_elites_kind();  // master/map_elites.cpp
AlgorithmKind cmaes_kind();       // master/cmaes.cpp

const std::vector<AlgorithmKind>& algorithm_kinds() {
  static const std::vector<AlgorithmKind> kinds{ga_kind(), map_elites_kind(), cmaes_kind()};
  return kinds;
}

}  // namespace bipedevo
