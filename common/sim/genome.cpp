#include "common/sim/genome.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/sim/body_plan.h"
#include "common/util/json_file.h"

namespace bipedevo {

double scale_gene(double gene, double lo, double hi) { return lo + (gene + 1.0) * 0.5 * (hi - lo); }

Morphology decode_morphology(std::span<const double> genes, Controller controller, const ModelConfig& model) {
  const int offset = layout_for(controller).morphology_offset();
  auto radius = [&](int i) { return scale_gene(genes[offset + i], model.limb_radius_min_ul, model.limb_radius_max_ul); };
  auto mass = [&](int i) { return scale_gene(genes[offset + i], model.limb_mass_min_um, model.limb_mass_max_um); };
  return Morphology{.lower_leg_radius_ul = radius(0),
                    .lower_leg_mass_um = mass(0),
                    .upper_leg_radius_ul = radius(1),
                    .upper_leg_mass_um = mass(1),
                    .waist_radius_ul = radius(2),
                    .waist_mass_um = mass(2)};
}

double round_gene(double value) { return std::round(value * 100.0) / 100.0; }

void validate_genes(std::span<const double> genes, Controller controller, int pairs, int leg_joints) {
  const int expected = layout_for(controller, pairs, leg_joints).genes();
  if (static_cast<int>(genes.size()) != expected) {
    std::string body = pairs == 1 ? "" : " on a body with " + std::to_string(pairs) + " pairs of legs";
    if (leg_joints != 3) body += (body.empty() ? " on legs of " : " of ") + std::to_string(leg_joints) + " joints";
    throw std::invalid_argument("genome for controller " + to_string(controller) + body + " must have " +
                                std::to_string(expected) + " genes, got " + std::to_string(genes.size()));
  }
  validate_gene_values(genes);
}

void validate_gene_values(std::span<const double> genes) {
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (!std::isfinite(genes[i])) {
      throw std::invalid_argument("gene " + std::to_string(i) + " is not a finite number");
    }
    if (genes[i] < -1.0 || genes[i] > 1.0) {
      std::ostringstream out;
      out << "gene " << i << " must be in [-1, 1], got " << genes[i];
      throw std::invalid_argument(out.str());
    }
  }
}

GenomeFile genome_file_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("genome file must hold a JSON object");
  GenomeFile file;
  auto controller = j.find("controller");
  if (controller == j.end() || !controller->is_string()) {
    throw std::invalid_argument("genome file needs \"controller\": the name of a controller kind (bipedevo-worker --controllers)");
  }
  file.controller = controller_from_string(controller->get<std::string>());
  auto genes = j.find("genes");
  if (genes == j.end() || !genes->is_array()) throw std::invalid_argument("genome file needs \"genes\": [numbers]");
  for (std::size_t i = 0; i < genes->size(); ++i) {
    const auto& g = (*genes)[i];
    if (!g.is_number()) throw std::invalid_argument("gene " + std::to_string(i) + " is not a number: " + g.dump());
    file.genes.push_back(g.get<double>());
  }
  // A genome of a body from a file has that body's length, checked when it is evaluated on it.
  if (j.contains("body")) {
    validate_gene_values(file.genes);
  } else {
    validate_genes(file.genes, file.controller);
  }
  if (auto fitness = j.find("fitness"); fitness != j.end() && !fitness->is_null()) {
    if (!fitness->is_number()) throw std::invalid_argument("\"fitness\" must be a number");
    file.fitness = fitness->get<double>();
  }
  if (auto origin = j.find("origin"); origin != j.end() && origin->is_string()) file.origin = origin->get<std::string>();
  if (auto settings = j.find("settings"); settings != j.end()) {
    ModelConfig model = settings->get<ModelConfig>();
    model.validate();
    file.settings = model;
  }
  if (auto steps = j.find("evaluation_steps"); steps != j.end()) {
    if (!steps->is_number_integer() || *steps < 1 || *steps > kMaxSteps) {
      throw std::invalid_argument("\"evaluation_steps\" must be an integer in [1, " + std::to_string(kMaxSteps) +
                                  "], got " + steps->dump());
    }
    file.evaluation_steps = steps->get<int>();
  }
  if (auto body = j.find("body"); body != j.end()) {
    if (!body->is_object() || !body->contains("name") || !body->contains("digest") || !(*body)["name"].is_string() ||
        !(*body)["digest"].is_string()) {
      throw std::invalid_argument("\"body\" must be {\"name\": ..., \"digest\": ...}");
    }
    file.body = BodyReference{(*body)["name"].get<std::string>(), (*body)["digest"].get<std::string>()};
  }
  return file;
}

nlohmann::json to_json(const GenomeFile& file) {
  nlohmann::json j = {{"controller", to_string(file.controller)}, {"genes", file.genes}};
  if (file.fitness) j["fitness"] = *file.fitness;
  if (!file.origin.empty()) j["origin"] = file.origin;
  if (file.settings) {
    j["settings"] = *file.settings;
    j["settings_fingerprint"] = settings_fingerprint(*file.settings);
  }
  if (file.evaluation_steps) j["evaluation_steps"] = *file.evaluation_steps;
  if (file.body) j["body"] = {{"name", file.body->name}, {"digest", file.body->digest}};
  return j;
}

GenomeFile load_genome_file(const std::filesystem::path& path) {
  const nlohmann::json j = read_json_file(path);
  try {
    return genome_file_from_json(j);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path.string() + ": " + error.what());
  }
}

void save_genome_file(const std::filesystem::path& path, const GenomeFile& file) {
  write_file_atomically(path, to_json(file).dump(2) + "\n");
}

}  // namespace bipedevo
