// The genetic algorithm of Sec. 4: keep the best, tournament selection among them, one-point
// crossover and mutation by uniform replacement, genes with two decimals. It never sees the
// network: a generation's new genomes are scored by whatever Evaluator it is given.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/sim/evaluation.h"
#include "common/sim/genome.h"
#include "master/random.h"

namespace bipedevo {

// What the 50 mutated copies are copies of.
enum class CopySource {
  kSurvivors,   // tournament among the kept 100, like the crossover parents: default
  kPopulation,  // tournament among the whole evaluated previous generation (200)
};

struct GaConfig {
  int population = 200;
  int generations = 300;
  int survivors = 100;
  int tournament_size = 3;
  int crossover_pairs = 25;  // each gives two children
  int mutated_copies = 50;
  double mutations_per_genome = 7.0;  // mean gene replacements per new genome
  bool mutate_crossover_children = true;  // "seven mutations for each new genome created"
  CopySource copy_source = CopySource::kSurvivors;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the bad value (e.g. survivors + children != population).
  void validate(int genome_length) const;
  // Sec. 4's proportions for another population size: half survive, a quarter of the population
  // are crossover children (pairs rounded down), the rest mutated copies (100 / 25 / 50 at 200).
  void proportion_to(int population_size);
  friend bool operator==(const GaConfig&, const GaConfig&) = default;
};

[[nodiscard]] std::string to_string(CopySource source);
CopySource copy_source_from_string(const std::string& text);
inline void from_string(const std::string& text, CopySource& source) { source = copy_source_from_string(text); }

// How a genome came to be (Sec. 4).
// kSeeded: --initial-population; kMigrant: from another island; kSampled: drawn by CMA-ES.
enum class Origin { kRandom, kCrossover, kMutation, kSeeded, kMigrant, kSampled };
[[nodiscard]] std::string to_string(Origin origin);
void from_string(const std::string& text, Origin& origin);

struct Individual {
  std::uint64_t id = 0;           // unique within the run, in creation order
  std::vector<double> genes;
  Origin origin = Origin::kRandom;
  std::optional<EvaluationResult> result;  // empty until evaluated

  [[nodiscard]] double fitness() const { return result ? result->fitness : 0.0; }
};

// Orders genomes by their genes (exact double comparison): twins within a generation, distinct
// genomes of a population.
struct GenesLess {
  bool operator()(std::span<const double> a, std::span<const double> b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }
};

// Best first; ties keep the earlier position (stable), so the order depends on nothing else.
void sort_by_fitness(std::vector<Individual>& population);

// Index of the fittest of `size` uniform draws (with replacement) from `pool` (sorted best first
// or not: compares fitness, ties to the lower index).
std::size_t tournament(std::span<const Individual> pool, int size, Random& random);

// One-point crossover at `cut` in [1, n-1]: a's prefix + b's suffix, and b's prefix + a's suffix.
std::pair<std::vector<double>, std::vector<double>> one_point_crossover(std::span<const double> a,
                                                                        std::span<const double> b, std::size_t cut);

// Replaces each gene with probability mean / n by a fresh uniform gene; returns the count.
int mutate(std::vector<double>& genes, double mean_mutations, Random& random);

// Random genomes of the given length (generation 0).
std::vector<Individual> random_population(int size, int genome_length, Random& random, std::uint64_t& next_id);

// The next generation's new genomes from an evaluated, sorted population: crossover children
// first, then mutated copies. Survivors are population[0, survivors).
std::vector<Individual> breed(std::span<const Individual> sorted_population, const GaConfig& config, Random& random,
                              std::uint64_t& next_id);

// Generation 0: the `initial` genomes in their order (origin kSeeded), then random ones up to
// `size`. With no initial genomes it is random_population, the paper's.
std::vector<Individual> first_generation(int size, int genome_length, std::span<const std::vector<double>> initial,
                                         Random& random, std::uint64_t& next_id);

// Sec. 4's generation step: generation 0 is first_generation (random, or seeded); after it, the
// best `survivors` of the evaluated population keep their place (and fitness), followed by their
// children (breed).
std::vector<Individual> next_generation(std::span<const Individual> population, int generation, const GaConfig& config,
                                        int genome_length, Random& random, std::uint64_t& next_id,
                                        std::span<const std::vector<double>> initial = {});

}  // namespace bipedevo
