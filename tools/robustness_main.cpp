// bipedevo-robustness: how much a walker withstands (the "further tests of robustness" of the
// paper's discussion). Pushes the waist sideways (lateral, y) and forward (frontal, x) with
// forces of increasing size for a few steps in the middle of its walk, and evaluates it under
// frictions scaled around the evolved value; prints one JSON object.
//
// A push is withstood when the biped is still going `--recovery-steps` after it (or as long as
// it went without the push, if that is sooner); a friction when the biped lasts at least 90% of
// its unchanged run, and "withstood walking" when it also covers at least half its unchanged
// distance (a biped treading on the spot lasts too). The push starts at --push-step, or halfway through the unpushed walk if
// that ends sooner, so that it always lands on a walking biped.
//   bipedevo-robustness --eval GENOME.json [--steps 5000] [--push-step 2500] [--push-steps 10]
//                       [--recovery-steps 500]
//
// With --curve-rows R1,R2,... it pushes at each of those rows instead (docs/MODEL.md, "Robustness
// over the gait cycle"; python/bipedevo/studies/robustness_curve.py picks the rows from the stride): every row x 4
// directions x the magnitude ladder, and from every row each friction factor, each a fresh walk of
// --steps steps, withstood when it completes them and covers at least half the unpushed distance.
// Prints one JSON object with every walk's outcome.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/sim/controllers.h"
#include "common/sim/evaluation.h"

namespace {

using namespace bipedevo;

// Of its unchanged distance, what a biped on another friction must cover to count as walking.
constexpr double kWalkingDistanceFraction = 0.5;

EvaluationResult run(const GenomeFile& genome, const ModelConfig& model, int steps, StepHook* hook) {
  const BipedModel biped = BipedModel::build(model, decode_morphology(genome.genes, genome.controller, model));
  const std::unique_ptr<CommandSource> controller = kind_of(genome.controller).make(biped, genome.genes, genome.controller);
  return simulate(biped, *controller, steps, nullptr, hook);
}

nlohmann::json outcome(const EvaluationResult& r) {
  return {{"fitness", r.fitness}, {"steps", r.steps}, {"stop", to_string(r.stop)}};
}

// The ground friction becomes friction_mu x `factor` at step `from` and stays so.
class FrictionFrom final : public StepHook {
 public:
  FrictionFrom(int from, double factor) : from_(from), factor_(factor) {}
  void before_step(int step, BipedWorld& world) override {
    if (step == from_) world.set_friction_scale(factor_);
  }

 private:
  int from_;
  double factor_;
};

// The curve's ladders (docs/MODEL.md, "Robustness over the gait cycle").
constexpr std::array kCurveForces{5.0, 10.0, 20.0, 40.0, 60.0, 80.0, 120.0, 160.0};
constexpr std::array kCurveFrictions{0.5, 0.7, 0.8, 0.9, 1.1, 1.25, 1.5};
struct Direction {
  const char* name;
  Vec3 axis;
};
constexpr std::array kCurveDirections{Direction{"forward", {1, 0, 0}}, Direction{"backward", {-1, 0, 0}},
                                      Direction{"left", {0, 1, 0}}, Direction{"right", {0, -1, 0}}};

// Runs `jobs` on `threads` threads, each job once; returns their results in order.
std::vector<nlohmann::json> run_all(const std::vector<std::function<nlohmann::json()>>& jobs, int threads) {
  std::vector<nlohmann::json> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < jobs.size(); i = next++) results[i] = jobs[i]();
    });
  }
  for (std::thread& thread : pool) thread.join();
  return results;
}

// Every pushed and friction-changed walk of the curve, from the rows given.
nlohmann::json curve(const GenomeFile& genome, const ModelConfig& model, int steps, int push_steps,
                     const std::vector<int>& rows, int threads) {
  const EvaluationResult baseline = run(genome, model, steps, nullptr);
  auto withstood = [&](const EvaluationResult& r) {
    return r.steps >= steps && r.fitness >= kWalkingDistanceFraction * baseline.fitness;
  };
  std::vector<std::function<nlohmann::json()>> jobs;
  for (int row : rows) {
    for (const Direction& direction : kCurveDirections) {
      for (double force : kCurveForces) {
        jobs.emplace_back([&, row, direction, force] {
          WaistPush push(row, push_steps, {force * direction.axis.x, force * direction.axis.y, 0});
          const EvaluationResult r = run(genome, model, steps, &push);
          return nlohmann::json{{"kind", "push"}, {"row", row}, {"direction", direction.name}, {"force", force},
                                {"result", outcome(r)}, {"withstood", withstood(r)}};
        });
      }
    }
    for (double factor : kCurveFrictions) {
      jobs.emplace_back([&, row, factor] {
        FrictionFrom change(row, factor);
        const EvaluationResult r = run(genome, model, steps, &change);
        return nlohmann::json{{"kind", "friction"}, {"row", row}, {"factor", factor},
                              {"result", outcome(r)}, {"withstood", withstood(r)}};
      });
    }
  }
  return {{"baseline", outcome(baseline)}, {"steps", steps}, {"push_steps", push_steps}, {"rows", rows},
          {"walks", run_all(jobs, threads)}};
}

// "2512,2540" -> {2512, 2540}; throws std::invalid_argument naming a bad or out-of-range row.
std::vector<int> parse_rows(const std::string& text, int steps) {
  std::vector<int> rows;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    std::size_t used = 0;
    int row = -1;
    try {
      row = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || part.empty() || row < 0 || row >= steps) {
      throw std::invalid_argument("--curve-rows: '" + part + "' is not a step in [0, " + std::to_string(steps) + ")");
    }
    rows.push_back(row);
  }
  return rows;
}

// The single push at `push_step` (or halfway through a shorter walk), lateral and frontal, both
// signs, forces doubling until one is not withstood; and the frictions.
nlohmann::json one_push(const GenomeFile& genome, const std::string& path, const ModelConfig& model, int steps,
                        int push_step, int push_steps, int recovery_steps) {
  const EvaluationResult baseline = run(genome, model, steps, nullptr);
  const int start = std::min(push_step, baseline.steps / 2);
  const int must_reach = std::min(baseline.steps, start + push_steps + recovery_steps);
  nlohmann::json out = {{"genome", path}, {"baseline", outcome(baseline)}, {"push_step", start},
                        {"must_reach_step", must_reach}};
  auto withstands = [&](const EvaluationResult& r) { return r.steps >= must_reach; };
  // Forces in um ul/s^2 on the waist; the impulse is force x duration.
  for (const auto& [name, axis] : {std::pair{"lateral", Vec3{0, 1, 0}}, std::pair{"frontal", Vec3{1, 0, 0}}}) {
    nlohmann::json trials = nlohmann::json::array();
    double largest = 0;
    for (double force : {2.0, 5.0, 10.0, 20.0, 40.0, 80.0, 160.0}) {
      bool all = true;
      for (double sign : {1.0, -1.0}) {
        WaistPush push(start, push_steps, {sign * force * axis.x, sign * force * axis.y, 0});
        const EvaluationResult r = run(genome, model, steps, &push);
        trials.push_back({{"force", sign * force}, {"impulse", sign * force * push_steps * model.time_step_s},
                          {"result", outcome(r)}, {"withstood", withstands(r)}});
        all = all && withstands(r);
      }
      if (!all) break;
      largest = force;
    }
    out[name] = {{"largest_force_withstood", largest},
                 {"largest_impulse_withstood", largest * push_steps * model.time_step_s},
                 {"trials", trials}};
  }
  nlohmann::json friction = nlohmann::json::array();
  for (double factor : {0.5, 0.7, 0.8, 0.9, 1.1, 1.25, 1.5}) {
    ModelConfig changed = model;
    changed.friction_mu = model.friction_mu * factor;
    const EvaluationResult r = run(genome, changed, steps, nullptr);
    const bool lasts = r.steps >= 0.9 * baseline.steps;
    const double distance_fraction = baseline.fitness > 0 ? r.fitness / baseline.fitness : 0.0;
    friction.push_back({{"friction_mu", changed.friction_mu}, {"result", outcome(r)}, {"withstood", lasts},
                        {"distance_fraction", distance_fraction},
                        {"withstood_walking", lasts && distance_fraction >= kWalkingDistanceFraction}});
  }
  out["friction"] = friction;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bipedevo-robustness: pushes and friction changes against an evolved walker"};
  std::string path;
  int steps = 5000, push_step = 2500, push_steps = 10, recovery_steps = 500, threads = 1;
  std::string curve_rows;
  app.add_option("--eval", path, "genome file")->required();
  app.add_option("--steps", steps, "steps per trial (default 5000)");
  app.add_option("--push-step", push_step, "step at which the push starts (default 2500)");
  app.add_option("--push-steps", push_steps, "steps the push lasts (default 10)");
  app.add_option("--recovery-steps", recovery_steps, "steps it must keep going after a push (default 500)");
  app.add_option("--curve-rows", curve_rows, "push at each of these steps (comma-separated): the gait-cycle curve");
  app.add_option("--threads", threads, "walks run at once with --curve-rows (default 1)")->check(CLI::Range(1, 256));
  CLI11_PARSE(app, argc, argv);
  try {
    const GenomeFile genome = load_genome_file(path);
    const ModelConfig model = genome.settings.value_or(ModelConfig{});
    model.validate();
    if (!curve_rows.empty()) {
      std::cout << curve(genome, model, steps, push_steps, parse_rows(curve_rows, steps), threads).dump() << "\n";
      return 0;
    }
    std::cout << one_push(genome, path, model, steps, push_step, push_steps, recovery_steps).dump() << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-robustness: " << error.what() << "\n";
    return 2;
  }
}
