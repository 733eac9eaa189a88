#include "master/map_elites_config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

namespace bipedevo {
namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

double number(std::string_view text, std::string_view range) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("--map-ranges: \"" + std::string(range) + "\" is not MIN:MAX (two numbers)");
  }
  return value;
}

}  // namespace

std::size_t ArchiveShape::size() const {
  std::size_t n = 1;
  for (std::size_t i = 0; i < descriptors.size(); ++i) n *= static_cast<std::size_t>(cells);
  return n;
}

std::pair<double, double> default_range(GaitDescriptor descriptor) {
  switch (descriptor) {
    case GaitDescriptor::kPhaseLag: return {0.0, 360.0};
    case GaitDescriptor::kStepFrequency: return {0.0, 10.0};
    case GaitDescriptor::kStrideLength: return {0.0, 0.5};
    case GaitDescriptor::kDutyFactor: return {0.0, 1.0};
    case GaitDescriptor::kKneeAngle: return {-std::numbers::pi / 2, 0.0};  // the knee's stops
    case GaitDescriptor::kWaistHeight: return {0.4, 1.1};
    case GaitDescriptor::kVeer: return {0.0, 1.0};
  }
  return {0.0, 1.0};
}

ArchiveShape archive_shape(const MapElitesConfig& config) {
  ArchiveShape shape{.cells = config.cells};
  for (std::string_view name : split(config.descriptors, ',')) {
    const GaitDescriptor d = gait_descriptor_from_string(name);
    if (std::find(shape.descriptors.begin(), shape.descriptors.end(), d) != shape.descriptors.end()) {
      throw std::invalid_argument("--map-descriptors names " + std::string(name) + " twice");
    }
    shape.descriptors.push_back(d);
  }
  if (shape.descriptors.size() > 3) {
    throw std::invalid_argument("--map-descriptors: a grid has 1 to 3 descriptors, got " +
                                std::to_string(shape.descriptors.size()) + " (" + config.descriptors + ")");
  }
  if (config.ranges.empty()) {
    for (GaitDescriptor d : shape.descriptors) shape.ranges.push_back(default_range(d));
  } else {
    const std::vector<std::string_view> ranges = split(config.ranges, ',');
    if (ranges.size() != shape.descriptors.size()) {
      throw std::invalid_argument("--map-ranges gives " + std::to_string(ranges.size()) + " ranges for " +
                                  std::to_string(shape.descriptors.size()) + " descriptors (" + config.descriptors + ")");
    }
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const std::vector<std::string_view> ends = split(ranges[i], ':');
      if (ends.size() != 2) throw std::invalid_argument("--map-ranges: \"" + std::string(ranges[i]) + "\" is not MIN:MAX");
      const double min = number(ends[0], ranges[i]), max = number(ends[1], ranges[i]);
      if (min >= max) {
        throw std::invalid_argument("--map-ranges: " + std::string(to_string(shape.descriptors[i])) + "'s range " +
                                    std::string(ranges[i]) + " has min >= max");
      }
      shape.ranges.emplace_back(min, max);
    }
  }
  double cells = 1;
  for (std::size_t i = 0; i < shape.descriptors.size(); ++i) cells *= config.cells;
  if (cells > static_cast<double>(kMaxArchiveCells)) {
    throw std::invalid_argument("--map-cells " + std::to_string(config.cells) + " over " +
                                std::to_string(shape.descriptors.size()) + " descriptors is " +
                                std::to_string(static_cast<long long>(cells)) + " cells, more than " +
                                std::to_string(kMaxArchiveCells));
  }
  return shape;
}

}  // namespace bipedevo
