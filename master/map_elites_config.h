// MAP-Elites (beyond the paper; Mouret & Clune 2015): instead of one population climbing to one
// best walker, an archive of the best genome found for each kind of gait, the kinds a grid over
// 1-3 gait descriptors (docs/PROGRAMS.md, "MAP-Elites").
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "common/sim/gait_descriptors.h"

namespace bipedevo {

struct MapElitesConfig {
  // 1-3 descriptor names, comma-separated (gait_descriptors.h).
  std::string descriptors = "phase_lag,step_frequency";
  // "MIN:MAX" per descriptor, comma-separated, in the descriptors' order; "" for each one's
  // default range (default_range).
  std::string ranges;
  int cells = 20;            // per descriptor
  int initial_batch = 1000;  // random genomes first
  int batch_size = 200;      // mutated elites per batch after it
  int batches = 500;         // batches after the initial one
  friend bool operator==(const MapElitesConfig&, const MapElitesConfig&) = default;
};

// The most cells an archive may have (its elites and their genes live in memory).
inline constexpr std::size_t kMaxArchiveCells = 1'000'000;

// The grid an archive is: which descriptors, each one's range, cells per descriptor.
struct ArchiveShape {
  std::vector<GaitDescriptor> descriptors;
  std::vector<std::pair<double, double>> ranges;  // [min, max) per descriptor
  int cells = 0;
  [[nodiscard]] std::size_t size() const;  // cells ^ descriptors
  friend bool operator==(const ArchiveShape&, const ArchiveShape&) = default;
};

// A descriptor's range when none is given: what walks of the paper's biped span.
[[nodiscard]] std::pair<double, double> default_range(GaitDescriptor descriptor);

// The archive of CONFIG, validated. Throws std::invalid_argument naming the problem: an unknown
// or repeated descriptor, none or more than 3, a range that does not parse or has min >= max,
// fewer ranges than descriptors, more than kMaxArchiveCells cells.
[[nodiscard]] ArchiveShape archive_shape(const MapElitesConfig& config);

}  // namespace bipedevo
