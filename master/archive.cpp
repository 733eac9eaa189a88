#include "master/archive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace bipedevo {

std::optional<std::size_t> GridArchive::cell_of(const GaitDescriptors& descriptors) const {
  std::size_t cell = 0;
  for (std::size_t i = 0; i < shape_.descriptors.size(); ++i) {
    const double value = descriptors[static_cast<std::size_t>(shape_.descriptors[i])];
    if (std::isnan(value)) return std::nullopt;
    const auto [min, max] = shape_.ranges[i];
    const double scaled = std::floor((value - min) / (max - min) * shape_.cells);
    const double index = std::clamp(scaled, 0.0, static_cast<double>(shape_.cells - 1));
    cell = cell * static_cast<std::size_t>(shape_.cells) + static_cast<std::size_t>(index);
  }
  return cell;
}

std::vector<int> GridArchive::coordinates(std::size_t cell) const {
  std::vector<int> out(shape_.descriptors.size());
  for (std::size_t i = out.size(); i-- > 0;) {
    out[i] = static_cast<int>(cell % static_cast<std::size_t>(shape_.cells));
    cell /= static_cast<std::size_t>(shape_.cells);
  }
  return out;
}

bool GridArchive::insert(const Elite& elite) {
  if (!elite.result.descriptors) throw std::invalid_argument("an elite without gait descriptors");
  const std::optional<std::size_t> cell = cell_of(*elite.result.descriptors);
  if (!cell) return false;
  const auto it = elites_.find(*cell);
  if (it != elites_.end() && !(elite.result.fitness > it->second.result.fitness)) return false;
  elites_.insert_or_assign(*cell, elite);
  return true;
}

double GridArchive::coverage() const { return static_cast<double>(elites_.size()) / static_cast<double>(shape_.size()); }

double GridArchive::qd_score() const {
  double total = 0;
  for (const auto& [cell, elite] : elites_) total += std::max(0.0, elite.result.fitness);
  return total;
}

const Elite* GridArchive::best() const {
  const Elite* best = nullptr;
  for (const auto& [cell, elite] : elites_) {
    if (best == nullptr || elite.result.fitness > best->result.fitness) best = &elite;
  }
  return best;
}

nlohmann::json GridArchive::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [cell, elite] : elites_) {
    nlohmann::json descriptors = nlohmann::json::object();
    for (int i = 0; i < kGaitDescriptorCount; ++i) {
      const double value = (*elite.result.descriptors)[static_cast<std::size_t>(i)];
      descriptors[std::string(to_string(static_cast<GaitDescriptor>(i)))] =
          std::isnan(value) ? nlohmann::json() : nlohmann::json(value);
    }
    out.push_back({{"cell", cell},
                   {"coordinates", coordinates(cell)},
                   {"genome_id", elite.id},
                   {"fitness", elite.result.fitness},
                   {"steps", elite.result.steps},
                   {"stop", to_string(elite.result.stop)},
                   {"descriptors", std::move(descriptors)},
                   {"genes", elite.genes}});
  }
  return out;
}

GridArchive GridArchive::from_json(ArchiveShape shape, const nlohmann::json& elites) {
  GridArchive archive(std::move(shape));
  try {
    for (const nlohmann::json& e : elites) {
      Elite elite{.id = e.at("genome_id").get<std::uint64_t>(), .genes = e.at("genes").get<std::vector<double>>()};
      elite.result.fitness = e.at("fitness").get<double>();
      elite.result.steps = e.at("steps").get<int>();
      elite.result.stop = stop_reason_from_string(e.at("stop").get<std::string>());
      GaitDescriptors descriptors;
      for (int i = 0; i < kGaitDescriptorCount; ++i) {
        const nlohmann::json& value = e.at("descriptors").at(std::string(to_string(static_cast<GaitDescriptor>(i))));
        descriptors[static_cast<std::size_t>(i)] = value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
      }
      elite.result.descriptors = descriptors;
      const std::size_t cell = e.at("cell").get<std::size_t>();
      if (archive.cell_of(descriptors) != cell) {
        throw std::invalid_argument("elite " + std::to_string(elite.id) + " is recorded in cell " + std::to_string(cell) +
                                    ", which its descriptors do not fall in under this archive's shape");
      }
      if (!archive.elites_.emplace(cell, std::move(elite)).second) {
        throw std::invalid_argument("two elites in cell " + std::to_string(cell));
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("archive: ") + error.what());
  }
  return archive;
}

}  // namespace bipedevo
