#include "master/progress.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <span>

namespace bipedevo {

std::string to_string(RunPhase phase) {
  switch (phase) {
    case RunPhase::kStarting: return "starting";
    case RunPhase::kWaitingForWorkers: return "waiting_for_workers";
    case RunPhase::kEvaluating: return "evaluating";
    case RunPhase::kFinished: return "finished";
    case RunPhase::kServing: return "serving";
  }
  return "starting";
}

ProgressFigures progress_figures(const ProgressBoard& board, const EvaluatorCounters& counters) {
  ProgressFigures f;
  f.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - board.started).count();
  f.evaluations_done = board.evaluations_before_session + counters.evaluations_done;
  if (f.elapsed_seconds > 0) f.evaluations_per_second = static_cast<double>(counters.evaluations_done) / f.elapsed_seconds;
  if (board.generations_this_session > 0) {
    const double per_generation = f.elapsed_seconds / board.generations_this_session;
    f.remaining_seconds = per_generation * (board.generations - board.generation);
  }
  return f;
}

Diversity population_diversity(const std::vector<Individual>& population) {
  Diversity d;
  std::set<std::span<const double>, GenesLess> distinct;
  for (const Individual& individual : population) distinct.insert(individual.genes);
  // All pairs of up to kDiversitySample individuals (evenly spaced through a larger population):
  // the pairs grow with the square of the population, and this runs every generation.
  const std::size_t n = std::min(population.size(), kDiversitySample);
  const auto pick = [&](std::size_t i) -> const std::vector<double>& {
    return population[i * population.size() / n].genes;
  };
  double total = 0;
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::vector<double>& x = pick(a);
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::vector<double>& y = pick(b);
      double squares = 0;
      for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) squares += (x[k] - y[k]) * (x[k] - y[k]);
      total += x.empty() ? 0 : std::sqrt(squares / static_cast<double>(x.size()));
      ++pairs;
    }
  }
  d.mean_distance = pairs > 0 ? total / static_cast<double>(pairs) : 0;
  d.distinct = static_cast<int>(distinct.size());
  return d;
}

}  // namespace bipedevo
