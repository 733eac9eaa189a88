#include "worker/worker_main.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <algorithm>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/sim/controllers.h"
#include "common/sim/evaluation.h"
#include "common/sim/gait_descriptors.h"
#include "common/sim/genome_description.h"
#include "common/util/json_file.h"
#include "common/util/logging.h"
#include "common/cli/model_options.h"
#include "common/sim/trace_csv.h"
#include "common/replay/replay_file.h"
#include "common/sim/urdf_body.h"
#include "worker/video.h"
#include "worker/worker_config.h"

namespace bipedevo {
namespace {

// What --eval writes besides its result line.
struct EvalOutputs {
  std::string trace;   // per-step CSV
  std::string replay;  // self-contained HTML replay
  std::string video;   // .mp4 or .gif, rendered headless from the replay
  VideoOptions video_options;
  std::string body;    // a URDF file to evaluate the genome's controller on
  std::vector<std::string> feet;  // --feet: its foot links
  std::string units = "si";       // --body-units: its units of length and mass
};

// The settings a genome file is evaluated, described or exported under: those it records, changed
// where model flags are given (the flags alone for a file that records none).
ModelConfig settings_of(const GenomeFile& genome, const ModelConfig& flags_model, const ModelOptions& model_options) {
  return genome.settings ? with_given_options(*genome.settings, flags_model, model_options) : flags_model;
}

// A genome evolved on a body from a file is evaluated or described on that body only.
void require_its_body(const GenomeFile& genome, const std::string& path, const BodyPlan* body,
                      const std::string& body_path) {
  if (genome.body && body_reference(body) != genome.body) {
    throw std::invalid_argument(path + " was evolved on the body '" + genome.body->name + "' (digest " +
                                genome.body->digest + "): give its URDF file with --body" +
                                (body != nullptr ? " (" + body_path + " is another body, digest " + body_digest(*body) + ")"
                                                 : std::string()));
  }
}

// --eval: one genome file, under its recorded settings with the model flags given changing them.
// --steps defaults to the steps the file records it was selected under (else 2000).
int evaluate_file(const std::string& path, std::optional<int> steps_flag, const EvalOutputs& outputs,
                  const ModelConfig& flags_model, const ModelOptions& model_options) {
  const GenomeFile genome = load_genome_file(path);
  const int steps = steps_flag.value_or(genome.evaluation_steps.value_or(EvaluationSettings{}.steps));
  ModelConfig model = settings_of(genome, flags_model, model_options);
  model.validate();
  if (!outputs.video.empty()) outputs.video_options.validate(outputs.video);
  const bool settings_match = !genome.settings || *genome.settings == model;
  if (!settings_match) {
    std::cerr << "bipedevo-worker: warning: " << path << " was evolved under settings "
              << settings_fingerprint(*genome.settings) << ", evaluating under " << settings_fingerprint(model)
              << ": its fitness may not carry over\n";
  }
  TraceFanOut sinks;
  std::optional<TraceCsvWriter> trace;
  if (!outputs.trace.empty()) sinks.add(trace.emplace(outputs.trace));
  std::optional<ReplayRecorder> replay;
  if (!outputs.replay.empty() || !outputs.video.empty()) sinks.add(replay.emplace(model.time_step_s));
  EvaluationSettings settings{.controller = genome.controller, .steps = steps, .model = model};
  if (!outputs.body.empty()) settings.body = std::make_shared<const BodyPlan>(load_urdf_body(outputs.body, outputs.feet, body_units_from_string(outputs.units)));
  // The gait descriptors are a biped's.
  settings.descriptors = !settings.body || settings.body->leg_count() == 2;
  require_its_body(genome, path, settings.body.get(), outputs.body);
  const EvaluationResult result = evaluate_genome(genome.genes, settings, sinks.empty() ? nullptr : &sinks);
  if (replay) {
    const std::string html = replay_html(replay->payload(replay_about(genome, settings, result)),
                                         "bipedevo replay: " + std::filesystem::path(path).filename().string());
    if (!outputs.replay.empty()) write_file_atomically(outputs.replay, html);
    if (!outputs.video.empty()) render_video(html, outputs.video, outputs.video_options, replay->frames(), model.time_step_s);
  }
  nlohmann::json out = {{"fitness", result.fitness},
                        {"steps", result.steps},
                        {"stop", to_string(result.stop)},
                        {"controller", to_string(genome.controller)},
                        {"settings_fingerprint", settings_fingerprint(model)},
                        {"settings_match", settings_match},
                        {"body", settings.body ? settings.body->name : "paper-biped (built in)"}};
  if (result.descriptors) {
    nlohmann::json descriptors = nlohmann::json::object();  // null where the walk does not define one
    for (int i = 0; i < kGaitDescriptorCount; ++i) {
      const double value = (*result.descriptors)[static_cast<std::size_t>(i)];
      descriptors[std::string(to_string(static_cast<GaitDescriptor>(i)))] = std::isnan(value) ? nlohmann::json() : nlohmann::json(value);
    }
    out["descriptors"] = std::move(descriptors);
  }
  std::cout << out.dump() << std::endl;
  return 0;
}

// The commands on one genome file (--eval, --describe, --export-urdf) and --controllers.
struct FileCommands {
  std::string eval, describe, export_urdf;
  bool controllers = false;
  int steps = 2000;
  EvalOutputs outputs;
  CLI::Option* steps_option = nullptr;
  CLI::Option* body_option = nullptr;
};

void add_file_commands(CLI::App& app, CLI::Option* connect, FileCommands& c) {
  auto* eval = app.add_option("--eval", c.eval, "evaluate this genome file (JSON) and print the result");
  connect->excludes(eval);
  auto* describe = app.add_option("--describe", c.describe,
                                  "print what this genome file means (gene layout, body, initial commands, settings) "
                                  "as JSON, without evaluating");
  describe->excludes(connect)->excludes(eval);
  app.add_flag("--controllers", c.controllers,
               std::string("print the registered controller kinds as JSON (name, what it is, genes on the paper's "
                           "biped) and exit"))
      ->excludes(connect)->excludes(eval)->excludes(describe);
  app.add_option("--export-urdf", c.export_urdf,
                 "print the body of this genome file (its morphology decoded) as URDF, which --body reads back")
      ->excludes(connect)->excludes(eval)->excludes(describe);
  c.body_option = app.add_option("--body", c.outputs.body,
                                 "with --eval or --describe: the genome's controller on the body of this URDF "
                                 "file (a trunk and pairs of legs; the morphology genes are then not used)");
  app.add_option("--feet", c.outputs.feet,
                 "with --body: the links that are the feet, comma-separated (sided by where they start, paired front "
                 "to back), when the file's tree does not make them plain")
      ->delimiter(',')
      ->needs(c.body_option);
  app.add_option("--body-units", c.outputs.units,
                 "with --body: the file's units, \"si\" (metres and kilograms as they are) or LENGTH,MASS: ul per "
                 "unit of its lengths, um per unit of its masses")
      ->needs(c.body_option);
  c.steps_option = app.add_option("--steps", c.steps, "with --eval: simulation steps (default: the file's evaluation_steps, else 2000)");
  app.add_option("--trace", c.outputs.trace, "with --eval: write a per-step CSV trace here");
  app.add_option("--replay", c.outputs.replay, "with --eval: write a self-contained HTML 3D replay here (opens offline)");
  app.add_option("--video", c.outputs.video, "with --eval: render the replay headless to this .mp4 or .gif "
                                             "(Chromium and ffmpeg; no display needed)");
  app.add_option("--video-size", c.outputs.video_options.size, "with --video: WIDTHxHEIGHT in pixels")
      ->default_str(c.outputs.video_options.size);
  app.add_option("--video-fps", c.outputs.video_options.fps, "with --video: frames per second of simulated time")
      ->default_str(std::to_string(c.outputs.video_options.fps));
}

void print_controllers() {
  nlohmann::json kinds = nlohmann::json::array();
  for (const ControllerKind& kind : controller_kinds()) {
    kinds.push_back({{"name", kind.name}, {"help", kind.help}, {"genes", kind.layout(1, 3).genes()}});
  }
  std::cout << kinds.dump(2) << std::endl;
}

void export_urdf(const std::string& path, const ModelConfig& model, const ModelOptions& model_options) {
  const GenomeFile genome = load_genome_file(path);
  if (genome.body) {
    throw std::invalid_argument(path + " was evolved on the body '" + genome.body->name +
                                "', a file already: --export-urdf writes the paper's biped of a genome's morphology genes");
  }
  const ModelConfig settings = settings_of(genome, model, model_options);
  settings.validate();
  std::cout << to_urdf(BipedModel::build(settings, decode_morphology(genome.genes, genome.controller, settings)).body);
}

// Runs the file command given, if any: its exit code. Throws std::invalid_argument for bad input.
std::optional<int> run_file_command(const FileCommands& c, const ModelConfig& model, const ModelOptions& model_options) {
  if (c.body_option->count() > 0 && c.eval.empty() && c.describe.empty()) {
    throw std::invalid_argument("--body goes with --eval or --describe");
  }
  if (c.controllers) {
    print_controllers();
    return 0;
  }
  if (!c.describe.empty()) {
    const GenomeFile genome = load_genome_file(c.describe);
    const ModelConfig settings = settings_of(genome, model, model_options);
    std::optional<BodyPlan> body;
    if (!c.outputs.body.empty()) body = load_urdf_body(c.outputs.body, c.outputs.feet, body_units_from_string(c.outputs.units));
    require_its_body(genome, c.describe, body ? &*body : nullptr, c.outputs.body);
    std::cout << describe_genome(genome, settings, body ? &*body : nullptr).dump(2) << std::endl;
    return 0;
  }
  if (!c.export_urdf.empty()) {
    export_urdf(c.export_urdf, model, model_options);
    return 0;
  }
  if (!c.eval.empty()) {
    if (c.steps < 1 || c.steps > kMaxSteps) {
      throw std::invalid_argument("--steps must be in [1, " + std::to_string(kMaxSteps) + "], got " + std::to_string(c.steps));
    }
    return evaluate_file(c.eval, c.steps_option->count() > 0 ? std::optional<int>(c.steps) : std::nullopt, c.outputs,
                         model, model_options);
  }
  return std::nullopt;
}

// The flags of serving a master (not --eval's).
void add_serving_options(CLI::App& app, WorkerConfig& config) {
  visit_worker_fields(config, [&](const char* name, auto& field, const char* help, const auto& range) {
    add_field_option(app, name, field, help, range);
  });
}

// Serving a master happens in bipedevo-worker-serve, beside this binary: the same process (pid,
// arguments) becomes it, so that --eval and --describe never load ZeroMQ and protobuf.
int exec_serving(char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path serving = self.parent_path() / "bipedevo-worker-serve";
  if (error || !std::filesystem::exists(serving)) {
    std::cerr << "bipedevo-worker: cannot serve a master: " << serving.string() << " is missing (it is built and "
              << "installed beside bipedevo-worker)\n";
    return 2;
  }
  ::execv(serving.c_str(), argv);
  std::cerr << "bipedevo-worker: cannot start " << serving.string() << ": " << std::strerror(errno) << "\n";
  return 2;
}

}  // namespace

int worker_main(int argc, char** argv, ServeFunction serve) {
  CLI::App app{"bipedevo-worker: evaluates biped genomes for a bipedevo-master, or one genome file with --eval"};
  WorkerConfig config;
  FileCommands files;
  auto* connect = app.add_option("--connect", config.connect, "master endpoint, e.g. tcp://127.0.0.1:5555");
  ModelConfig model;
  add_file_commands(app, connect, files);
  add_serving_options(app, config);
  const ModelOptions model_options = add_model_options(app, model);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  try {
    log::init("worker", log::level_from_string(config.log_level));
    if (const std::optional<int> done = run_file_command(files, model, model_options)) return *done;
    if (connect->count() == 0) throw std::invalid_argument("give --connect ENDPOINT (serve a master) or --eval FILE");
    config.validate();
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-worker: " << error.what() << "\n";
    return 2;
  }
  if (serve == nullptr) return exec_serving(argv);
  const std::atomic<bool>& stop_requested = stop_on_signals({SIGINT, SIGTERM});
  try {
    return serve(config, stop_requested);
  } catch (const std::invalid_argument& error) {
    std::cerr << "bipedevo-worker: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-worker: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace bipedevo
