#include "tools/progress_json.h"

#include <cmath>

namespace bipedevo {

nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json progress_json(const wire::ProgressReply& p, bool with_best_genes) {
  nlohmann::json j = {{"run_id", p.run_id},
                      {"controller", p.controller},
                      {"state", p.state},
                      {"generation", p.generation},
                      {"generations", p.generations},
                      {"best_fitness", number_or_null(p.best_fitness)},
                      {"mean_fitness", number_or_null(p.mean_fitness)},
                      {"median_fitness", number_or_null(p.median_fitness)},
                      {"evaluations_done", p.evaluations_done},
                      {"evaluations_per_second", p.evaluations_per_second},
                      {"evaluations_in_flight", p.evaluations_in_flight},
                      {"evaluations_queued", p.evaluations_queued},
                      {"workers_connected", p.workers_connected},
                      {"elapsed_seconds", p.elapsed_seconds},
                      {"remaining_seconds", p.remaining_seconds < 0 ? nlohmann::json() : nlohmann::json(p.remaining_seconds)}};
  if (with_best_genes) j["best_genes"] = p.best_genes;
  return j;
}

}  // namespace bipedevo
