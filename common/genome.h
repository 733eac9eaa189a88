// The genome (Sec. 4): floats in [-1, 1] with two decimals. Gene order, for a controller with
// n sensory inputs per leg (4 decoupled, 7 with global sensing):
//   [0, H)            input->hidden weights, hidden neuron j's row: n inputs, then bias B1
//                     (H = 4 (n + 1))
//   [H, H+16)         hidden->hidden recurrent weights, row j: from hidden 0..3 (previous step)
//   [H+16, W)         hidden->output weights, output k's row: hidden 0..3, then bias B2
//                     (outputs: hip roll, hip pitch, knee; W = H + 16 + 15 = 51 or 63)
//   [W, W+3)          morphology: lower leg, upper leg, waist (radius and mass of each link)
//   [W+3, W+9)        initial commands, the paper's order: left knee, left hip roll, left hip
//                     pitch, right hip pitch, right hip roll, right knee
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/model_config.h"

namespace bipedevo {

enum class Controller {
  kDecoupled,  // Sec. 3.1: 4 inputs per leg
  kGlobal,     // Sec. 3.2: + waist orientation, waist and own foot sagittal position
};

[[nodiscard]] std::string to_string(Controller controller);
// Throws std::invalid_argument for anything but "decoupled" or "global".
Controller controller_from_string(const std::string& text);

// Sizes of one rhythm generator and of the genome that encodes it.
struct GenomeLayout {
  static constexpr int kHidden = 4;
  static constexpr int kOutputs = 3;
  static constexpr int kMorphology = 3;
  static constexpr int kInitialCommands = 6;

  int inputs = 0;  // sensory inputs per leg

  [[nodiscard]] int input_weights() const { return kHidden * (inputs + 1); }
  [[nodiscard]] int recurrent_weights() const { return kHidden * kHidden; }
  [[nodiscard]] int output_weights() const { return kOutputs * (kHidden + 1); }
  [[nodiscard]] int weights() const { return input_weights() + recurrent_weights() + output_weights(); }
  [[nodiscard]] int morphology_offset() const { return weights(); }
  [[nodiscard]] int initial_commands_offset() const { return weights() + kMorphology; }
  [[nodiscard]] int genes() const { return initial_commands_offset() + kInitialCommands; }
};

[[nodiscard]] GenomeLayout layout_for(Controller controller);

// Indices into the initial commands block, in the paper's order.
enum class InitialCommand { kLeftKnee, kLeftHipRoll, kLeftHipPitch, kRightHipPitch, kRightHipRoll, kRightKnee };

// The 3 morphology genes decoded: radius and mass of each evolved link.
struct Morphology {
  double lower_leg_radius_ul = 0;
  double lower_leg_mass_um = 0;
  double upper_leg_radius_ul = 0;
  double upper_leg_mass_um = 0;
  double waist_radius_ul = 0;
  double waist_mass_um = 0;
};

// A gene g in [-1, 1] maps linearly onto [lo, hi].
[[nodiscard]] double scale_gene(double gene, double lo, double hi);

// Morphology genes -> radii and masses within the model's evolved ranges.
[[nodiscard]] Morphology decode_morphology(std::span<const double> genes, Controller controller,
                                           const ModelConfig& model);

// Rounds to two decimals, as every gene is (Sec. 4).
[[nodiscard]] double round_gene(double value);

// Throws std::invalid_argument naming the first problem: wrong length for the controller, or
// gene i not finite or outside [-1, 1].
void validate_genes(std::span<const double> genes, Controller controller);

// A genome file: {"controller": ..., "genes": [...]} plus optional fitness, origin, settings.
struct GenomeFile {
  Controller controller = Controller::kDecoupled;
  std::vector<double> genes;
  std::optional<double> fitness;
  std::string origin;
  // The settings the genome was evolved/evaluated under, when the file records them.
  std::optional<ModelConfig> settings;
};

// Parses and validates; throws std::invalid_argument (bad content) naming the field.
GenomeFile genome_file_from_json(const nlohmann::json& j);
nlohmann::json to_json(const GenomeFile& file);
// Throws std::runtime_error for a missing/unreadable file or malformed JSON, naming the path.
GenomeFile load_genome_file(const std::filesystem::path& path);
void save_genome_file(const std::filesystem::path& path, const GenomeFile& file);

}  // namespace bipedevo
