// Islands (beyond the paper): several populations, each the paper's GA on its own seed, that
// evolve apart and exchange their best genomes every few generations (docs/PROGRAMS.md,
// "Islands"). One island is the paper's GA.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bipedevo {

// Where an island's emigrants go at a migration.
enum class Topology {
  kRing,    // island k sends to island k + 1 (the last to the first)
  kRandom,  // a ring over the islands in an order drawn afresh at each migration
};
[[nodiscard]] std::string to_string(Topology topology);
void from_string(const std::string& text, Topology& topology);

// The most genomes all islands together may hold (their populations live in memory).
inline constexpr int kMaxIslandGenomes = 10'000'000;

struct IslandConfig {
  int count = 1;                // islands; 1: the paper's single population
  int migration_interval = 10;  // generations between migrations; 0: none (independent runs)
  int migrants = 5;             // the best N of an island replace the worst N of the next
  Topology topology = Topology::kRing;

  // Whether generation `generation` (of `generations`) is bred from a population that received
  // migrants: every migration_interval generations, never generation 0.
  [[nodiscard]] bool migrates_into(int generation, int generations) const {
    return count > 1 && migration_interval > 0 && migrants > 0 && generation > 0 && generation < generations &&
           generation % migration_interval == 0;
  }
  friend bool operator==(const IslandConfig&, const IslandConfig&) = default;
};

// Island k's seed: the run's seed + k, so that without migration island k is the single run of
// that seed.
[[nodiscard]] inline std::uint64_t island_seed(std::uint64_t seed, int island) {
  return seed + static_cast<std::uint64_t>(island);
}

// Where each island's emigrants go at the migration into generation `generation`: targets[k] is
// the island k sends to. Every island sends to one other and receives from one other; a
// function of the run's seed and the generation alone.
[[nodiscard]] std::vector<int> migration_targets(const IslandConfig& islands, std::uint64_t seed, int generation);

}  // namespace bipedevo
