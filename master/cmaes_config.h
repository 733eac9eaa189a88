// CMA-ES's settings (--algorithm cmaes; Hansen, "The CMA Evolution Strategy: A Tutorial", 2016).
#pragma once

namespace bipedevo {

struct CmaesConfig {
  int lambda = 0;            // samples per generation; 0: 4 + floor(3 ln n), n the genes
  double sigma0 = 0.3;       // the first step size, in genes (which span [-1, 1])
  int evaluations = 30'000;  // the budget: the run ends with the generation that reaches it
  int restarts = 0;          // IPOP: restarts with twice the samples once a search has converged
  double tolfun = 1e-11;     // converged: a generation's and the last 10 bests' range below it (pycma's)
  friend bool operator==(const CmaesConfig&, const CmaesConfig&) = default;
};

}  // namespace bipedevo
