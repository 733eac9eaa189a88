// Cost of the simulation: one step, one 2000-step evaluation, and our overhead against the bare
// ODE step (collision + dWorldStep of the same bodies, no controller, no sensing).
#include <chrono>

#include <benchmark/benchmark.h>

#include "common/sim/controllers.h"
#include "common/sim/evaluation.h"

namespace bipedevo {
namespace {

// An evolved walker (decoupled, seed 3, dt 0.004): it completes 2000 steps, so every step is measured.
GenomeFile walker() { return load_genome_file(BIPEDEVO_BENCH_DATA "/walker-decoupled.json"); }

void BM_BareOdeStep(benchmark::State& state) {
  const GenomeFile genome = walker();
  const ModelConfig config = *genome.settings;
  const BipedModel model = BipedModel::build(config, decode_morphology(genome.genes, genome.controller, config));
  BipedWorld world(model);
  for (auto _ : state) world.step();
}
BENCHMARK(BM_BareOdeStep);

void BM_Evaluation2000Steps(benchmark::State& state) {
  const GenomeFile genome = walker();
  for (auto _ : state) {
    const EvaluationResult r = evaluate_genome(genome.genes, {.controller = genome.controller, .steps = 2000, .model = *genome.settings});
    benchmark::DoNotOptimize(r.fitness);
  }
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 2000, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Evaluation2000Steps)->Unit(benchmark::kMillisecond);

// The same walk, timing the bare world step apart from the rest of each simulation step.
void BM_StepOverheadAlongAWalk(benchmark::State& state) {
  const GenomeFile genome = walker();
  const ModelConfig config = *genome.settings;
  const BipedModel model = BipedModel::build(config, decode_morphology(genome.genes, genome.controller, config));
  using Clock = std::chrono::steady_clock;
  double bare = 0, total = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    // The body of simulate(), with the world step timed on its own.
    const std::unique_ptr<CommandSource> source = kind_of(genome.controller).make(model, genome.genes, genome.controller);
    CommandSource& controller = *source;
    BipedWorld world(model);
    BipedState s = world.state();
    s.contact = {true, true};
    MotorOutputs motor{};
    const auto start = Clock::now();
    for (int step = 0; step < 2000; ++step) {
      world.command(controller.commands(step, s, motor), s);
      const auto before = Clock::now();
      world.step();
      bare += std::chrono::duration<double>(Clock::now() - before).count();
      s = world.state();
      benchmark::DoNotOptimize(s.waist.z < model.knee_height_ul);
      ++steps;
    }
    total += std::chrono::duration<double>(Clock::now() - start).count();
  }
  state.counters["bare_step_us"] = 1e6 * bare / static_cast<double>(steps);
  state.counters["simulation_step_us"] = 1e6 * total / static_cast<double>(steps);
  state.counters["ratio"] = total / bare;
}
BENCHMARK(BM_StepOverheadAlongAWalk)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bipedevo

BENCHMARK_MAIN();
