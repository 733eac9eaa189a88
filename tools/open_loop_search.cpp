// Random search over open-loop rocking + scissor patterns (tools/open_loop.h): does the body
// walk at all under the model settings? Prints each pattern that completes the evaluation with
// at least 20 single-support alternations and more than 1 ul of progress.
//   bipedevo-open-loop-search [--patterns N] [--seed N] [--steps N] [model flags]
#include <iostream>

#include <random>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/cli/model_options.h"
#include "tools/open_loop.h"

int main(int argc, char** argv) {
  using namespace bipedevo;
  CLI::App app{"open-loop walking search"};
  int patterns = 600, steps = 2000;
  unsigned seed = 1;
  ModelConfig config;
  app.add_option("--patterns", patterns, "patterns to try (default 600)");
  app.add_option("--seed", seed, "random seed (default 1)");
  app.add_option("--steps", steps, "steps per pattern (default 2000)");
  add_model_options(app, config);
  CLI11_PARSE(app, argc, argv);
  try {
    config.validate();
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
  const Morphology mid{.lower_leg_radius_ul = 0.1, .lower_leg_mass_um = 0.25, .upper_leg_radius_ul = 0.1,
                       .upper_leg_mass_um = 0.25, .waist_radius_ul = 0.1, .waist_mass_um = 0.25};
  const BipedModel model = BipedModel::build(config, mid);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(0.3, 2.5), a(0.0, 0.26), b(0.0, 0.45), ph(-3.14, 3.14), k(-0.3, 0.0);
  int found = 0;
  for (int i = 0; i < patterns; ++i) {
    const OpenLoopPattern p{f(rng), a(rng), b(rng), ph(rng), k(rng)};
    OpenLoopSource source(p, config.time_step_s);
    ContactCounter contacts;
    const EvaluationResult r = simulate(model, source, steps, &contacts);
    if (r.stop == StopReason::kCompleted && contacts.single_support_alternations >= 20 && r.fitness > 1.0) {
      ++found;
      std::cout << fmt::format("pattern {}: f {} Hz, roll {}, pitch {}, phase {}, knee {} -> "
                               "{:.3f} ul, {} alternations\n",
                               i, p.frequency_hz, p.roll_amplitude_rad, p.pitch_amplitude_rad, p.pitch_phase_rad,
                               p.knee_rad, r.fitness, contacts.single_support_alternations);
    }
  }
  std::cout << fmt::format("{} of {} patterns walk\n", found, patterns);
  return 0;
}
