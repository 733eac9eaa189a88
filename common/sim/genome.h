// The genome (Sec. 4): floats in [-1, 1] with two decimals. Gene order, for a network with n
// sensory inputs, h hidden and o output neurons (GenomeLayout):
//   [0, I)            input->hidden weights, hidden neuron j's row: n inputs, then bias B1
//                     (I = h (n + 1))
//   [I, I+h*h)        hidden->hidden recurrent weights, row j: from hidden 0..h-1 (previous step)
//   [.., +h*h)        contralateral controller only: row j: from the OTHER leg's hidden 0..h-1
//                     (previous step)
//   [.., W)           hidden->output weights, output k's row: hidden 0..h-1, then bias B2
//   [W, W+3)          morphology: lower leg, upper leg, waist (radius and mass of each link)
//   [W+3, W+9)        initial commands, the paper's order: left knee, left hip roll, left hip
//                     pitch, right hip pitch, right hip roll, right knee
// decoupled: n 4, h 4, o 3 per leg (W 51, 60 genes); global: n 7 (W 63, 72 genes);
// contralateral: n 4 + the other leg's hidden (W 67, 76 genes); monolithic: one network,
// n 8 (left roll, pitch, knee, right roll, pitch, knee, left contact, right contact), h 3,
// o 6 (left roll, pitch, knee, right roll, pitch, knee) (W 60, 69 genes).
//
// A body with P pairs of legs (a URDF file, body_plan.h) and a per-limb controller: one network
// per pair (both legs of a pair share it: bilateral symmetry), so P weight blocks one after the
// other, pair by pair, each as above (the contralateral block then reads the mean of every other
// leg's hidden layer); the 3 morphology genes (not used: the body is the file's); and 3 initial
// commands per leg, leg by leg, a left leg's as knee, hip roll, hip pitch and a right leg's as
// hip pitch, hip roll, knee (for P = 1 the paper's order). A quadruped, decoupled: 2 x 51 + 3 +
// 12 = 117 genes. The monolithic network is the paper's biped's only.
//
// A body whose legs have J joint axes other than 3 (a humanoid's five: body_plan.h): each leg's
// network reads its J joint angles and its contact (decoupled and contralateral: n = J + 1; global:
// J + 4) and drives its J joints (o = J); J initial commands per leg, leg by leg, trunk to foot.
// Legs of five (a humanoid's), decoupled: a block of h (n + 1) + h h + o (h + 1) = 28 + 16 + 25 = 69
// genes, 69 + 3 + 10 = 82 in all.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/sim/model_config.h"

namespace bipedevo {

// A controller kind: what a genome's genes drive, by its place in the registry
// (common/sim/controllers.h, controller_kinds()). The paper's kinds are registered first, in this
// order, so their names below stay what they were:
//   decoupled      Sec. 3.1: one rhythm generator per leg, 4 inputs each, no link between them
//   global         Sec. 3.2: + waist orientation, waist and own foot sagittal position
//   contralateral  beyond the paper: decoupled, plus each leg's hidden layer fed by the other's
//   monolithic     Paul & Bongard 2001: one network, every sensor, 3 recurrent hidden, 6 outputs
struct Controller {
  int id = 0;
  static const Controller kDecoupled, kGlobal, kContralateral, kMonolithic;
  friend bool operator==(const Controller&, const Controller&) = default;
  friend auto operator<=>(const Controller&, const Controller&) = default;
};
inline constexpr Controller Controller::kDecoupled{0};
inline constexpr Controller Controller::kGlobal{1};
inline constexpr Controller Controller::kContralateral{2};
inline constexpr Controller Controller::kMonolithic{3};

// Its registered name ("decoupled", ...).
[[nodiscard]] std::string to_string(Controller controller);
// Throws std::invalid_argument naming every registered kind for anything else.
Controller controller_from_string(const std::string& text);
inline void from_string(const std::string& text, Controller& controller) { controller = controller_from_string(text); }

// Sizes of one network and of the genome that encodes it.
struct GenomeLayout {
  static constexpr int kMorphology = 3;

  int inputs = 0;              // sensory inputs per network
  int hidden = 4;              // hidden neurons per network
  int outputs = 3;             // motor outputs per network
  bool contralateral = false;  // hidden layer also fed by the other leg's hidden layer
  int networks = 2;            // 2: one per leg, a pair's legs the same weights; 1: one for the whole body
  int pairs = 1;               // pairs of legs; per-limb controllers: one weight block per pair
  int leg_joints = 3;          // joint axes per leg: a leg's initial commands (and, for the rhythm
                               // generators, its joint-angle inputs and its outputs)
  // A kind whose weight block is not the rhythm generator's: its genes per weight set (0: the
  // network's, from the sizes above).
  int block_genes = 0;

  [[nodiscard]] int legs() const { return 2 * pairs; }
  [[nodiscard]] int weight_sets() const { return networks == 1 ? 1 : pairs; }

  [[nodiscard]] int input_weights() const { return hidden * (inputs + 1); }
  [[nodiscard]] int recurrent_weights() const { return hidden * hidden; }
  [[nodiscard]] int contralateral_weights() const { return contralateral ? hidden * hidden : 0; }
  [[nodiscard]] int output_weights() const { return outputs * (hidden + 1); }
  // One network's weights (one weight block).
  [[nodiscard]] int network_weights() const {
    if (block_genes > 0) return block_genes;
    return input_weights() + recurrent_weights() + contralateral_weights() + output_weights();
  }
  [[nodiscard]] int weights() const { return weight_sets() * network_weights(); }
  [[nodiscard]] int morphology_offset() const { return weights(); }
  [[nodiscard]] int initial_commands_offset() const { return weights() + kMorphology; }
  [[nodiscard]] int initial_commands() const { return leg_joints * legs(); }
  [[nodiscard]] int genes() const { return initial_commands_offset() + initial_commands(); }
};

// The paper's biped (pairs 1, 3 joint axes a leg) or a body with `pairs` pairs of legs of
// `leg_joints` axes each, as the kind lays it out (controllers.cpp). Throws std::invalid_argument
// for a body the kind cannot drive (the monolithic controller on a body other than a biped) or
// pairs outside [1, kMaxLegs / 2], leg_joints outside [1, kMaxLegJoints].
[[nodiscard]] GenomeLayout layout_for(Controller controller, int pairs = 1, int leg_joints = 3);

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

// Throws std::invalid_argument naming the first problem: wrong length for the controller (on a
// body with `pairs` pairs of legs of `leg_joints` axes), or gene i not finite or outside [-1, 1].
void validate_genes(std::span<const double> genes, Controller controller, int pairs = 1, int leg_joints = 3);
// The values only (a genome file of a body from a file: its length is checked against the body).
void validate_gene_values(std::span<const double> genes);

// The body a genome was evolved on when it is not the paper's biped: the URDF file's robot name
// and the digest of its canonical text (urdf_body.h, body_digest).
struct BodyReference {
  std::string name;
  std::string digest;
  friend bool operator==(const BodyReference&, const BodyReference&) = default;
};

// A genome file: {"controller": ..., "genes": [...]} plus optional fitness, origin, settings, body.
struct GenomeFile {
  Controller controller = Controller::kDecoupled;
  std::vector<double> genes;
  std::optional<double> fitness;
  std::string origin;
  // The settings the genome was evolved/evaluated under, when the file records them.
  std::optional<ModelConfig> settings;
  // The steps per evaluation it was selected under, when the file records them.
  std::optional<int> evaluation_steps;
  // The body it was evolved on, when it is not the paper's biped built from its genes.
  std::optional<BodyReference> body;
};

// Parses and validates; throws std::invalid_argument (bad content) naming the field.
GenomeFile genome_file_from_json(const nlohmann::json& j);
nlohmann::json to_json(const GenomeFile& file);
// Throws std::runtime_error for a missing/unreadable file or malformed JSON, naming the path.
GenomeFile load_genome_file(const std::filesystem::path& path);
void save_genome_file(const std::filesystem::path& path, const GenomeFile& file);

}  // namespace bipedevo
