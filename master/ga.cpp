#include "master/ga.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace bipedevo {

std::string to_string(CopySource source) { return source == CopySource::kPopulation ? "population" : "survivors"; }

std::string to_string(Origin origin) {
  switch (origin) {
    case Origin::kRandom: return "random";
    case Origin::kCrossover: return "crossover";
    case Origin::kMutation: return "mutation";
    case Origin::kSeeded: return "seeded";
    case Origin::kMigrant: return "migrant";
    case Origin::kSampled: return "sampled";
  }
  return "random";
}

void from_string(const std::string& text, Origin& origin) {
  for (Origin o : {Origin::kRandom, Origin::kCrossover, Origin::kMutation, Origin::kSeeded, Origin::kMigrant, Origin::kSampled}) {
    if (text == to_string(o)) {
      origin = o;
      return;
    }
  }
  throw std::invalid_argument("origin must be random, crossover, mutation, seeded or migrant, got \"" + text + "\"");
}

CopySource copy_source_from_string(const std::string& text) {
  if (text == "survivors") return CopySource::kSurvivors;
  if (text == "population") return CopySource::kPopulation;
  throw std::invalid_argument("copy source must be survivors or population, got \"" + text + "\"");
}

void GaConfig::validate(int genome_length) const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(population >= 2 && population <= 1'000'000, "population must be in [2, 1000000], got " + std::to_string(population));
  require(generations >= 1 && generations <= 1'000'000, "generations must be in [1, 1000000], got " + std::to_string(generations));
  require(survivors >= 1 && survivors < population,
          "survivors must be in [1, population - 1], got " + std::to_string(survivors));
  require(tournament_size >= 1 && tournament_size <= survivors,
          "tournament size must be in [1, survivors], got " + std::to_string(tournament_size));
  require(crossover_pairs >= 0, "crossover pairs must be >= 0, got " + std::to_string(crossover_pairs));
  require(mutated_copies >= 0, "mutated copies must be >= 0, got " + std::to_string(mutated_copies));
  require(survivors + 2 * crossover_pairs + mutated_copies == population,
          "survivors + 2 x crossover pairs + mutated copies must equal the population (" + std::to_string(population) +
              "), got " + std::to_string(survivors) + " + 2 x " + std::to_string(crossover_pairs) + " + " +
              std::to_string(mutated_copies));
  require(mutations_per_genome >= 0 && mutations_per_genome <= genome_length,
          "mutations per genome must be in [0, genome length " + std::to_string(genome_length) + "], got " +
              std::to_string(mutations_per_genome));
}

void GaConfig::proportion_to(int population_size) {
  population = population_size;
  survivors = population_size / 2;
  const int children = population_size - survivors;
  crossover_pairs = children / 4;
  mutated_copies = children - 2 * crossover_pairs;
}

void sort_by_fitness(std::vector<Individual>& population) {
  std::stable_sort(population.begin(), population.end(),
                   [](const Individual& a, const Individual& b) { return a.fitness() > b.fitness(); });
}

std::size_t tournament(std::span<const Individual> pool, int size, Random& random) {
  std::size_t best = random.below(pool.size());
  for (int i = 1; i < size; ++i) {
    const std::size_t challenger = random.below(pool.size());
    const double f = pool[challenger].fitness();
    const double b = pool[best].fitness();
    if (f > b || (f == b && challenger < best)) best = challenger;
  }
  return best;
}

std::pair<std::vector<double>, std::vector<double>> one_point_crossover(std::span<const double> a,
                                                                        std::span<const double> b, std::size_t cut) {
  if (a.size() != b.size() || cut < 1 || cut >= a.size()) throw std::invalid_argument("bad crossover");
  std::vector<double> first(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut));
  first.insert(first.end(), b.begin() + static_cast<std::ptrdiff_t>(cut), b.end());
  std::vector<double> second(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(cut));
  second.insert(second.end(), a.begin() + static_cast<std::ptrdiff_t>(cut), a.end());
  return {std::move(first), std::move(second)};
}

int mutate(std::vector<double>& genes, double mean_mutations, Random& random) {
  const double p = mean_mutations / static_cast<double>(genes.size());
  int count = 0;
  for (double& gene : genes) {
    if (random.uniform01() < p) {
      gene = random.gene();
      ++count;
    }
  }
  return count;
}

std::vector<Individual> random_population(int size, int genome_length, Random& random, std::uint64_t& next_id) {
  std::vector<Individual> population(static_cast<std::size_t>(size));
  for (Individual& individual : population) {
    individual.id = next_id++;
    individual.origin = Origin::kRandom;
    individual.genes.resize(static_cast<std::size_t>(genome_length));
    for (double& gene : individual.genes) gene = random.gene();
  }
  return population;
}

std::vector<Individual> first_generation(int size, int genome_length, std::span<const std::vector<double>> initial,
                                         Random& random, std::uint64_t& next_id) {
  if (std::cmp_greater(initial.size(), size)) {
    throw std::invalid_argument(std::to_string(initial.size()) + " initial genomes for a population of " +
                                std::to_string(size));
  }
  std::vector<Individual> population;
  population.reserve(static_cast<std::size_t>(size));
  for (const std::vector<double>& genes : initial) {
    population.push_back(Individual{.id = next_id++, .genes = genes, .origin = Origin::kSeeded, .result = {}});
  }
  std::vector<Individual> rest =
      random_population(size - static_cast<int>(initial.size()), genome_length, random, next_id);
  population.insert(population.end(), std::make_move_iterator(rest.begin()), std::make_move_iterator(rest.end()));
  return population;
}

std::vector<Individual> breed(std::span<const Individual> sorted_population, const GaConfig& config, Random& random,
                              std::uint64_t& next_id) {
  const auto survivors = sorted_population.first(static_cast<std::size_t>(config.survivors));
  const std::size_t length = survivors.front().genes.size();
  std::vector<Individual> children;
  children.reserve(static_cast<std::size_t>(2 * config.crossover_pairs + config.mutated_copies));
  auto add = [&](std::vector<double> genes, Origin origin) {
    children.push_back(Individual{.id = next_id++, .genes = std::move(genes), .origin = origin, .result = {}});
  };
  // 25 pairwise one-point crossings: 50 children, parents drawn by tournament among survivors.
  for (int pair = 0; pair < config.crossover_pairs; ++pair) {
    const auto& a = survivors[tournament(survivors, config.tournament_size, random)].genes;
    const auto& b = survivors[tournament(survivors, config.tournament_size, random)].genes;
    const std::size_t cut = length < 2 ? 1 : 1 + random.below(length - 1);
    auto [first, second] = one_point_crossover(a, b, cut);
    if (config.mutate_crossover_children) {
      mutate(first, config.mutations_per_genome, random);
      mutate(second, config.mutations_per_genome, random);
    }
    add(std::move(first), Origin::kCrossover);
    add(std::move(second), Origin::kCrossover);
  }
  // 50 mutated copies.
  const auto copy_pool = config.copy_source == CopySource::kPopulation ? sorted_population : survivors;
  for (int copy = 0; copy < config.mutated_copies; ++copy) {
    std::vector<double> genes = copy_pool[tournament(copy_pool, config.tournament_size, random)].genes;
    mutate(genes, config.mutations_per_genome, random);
    add(std::move(genes), Origin::kMutation);
  }
  return children;
}

std::vector<Individual> next_generation(std::span<const Individual> population, int generation, const GaConfig& config,
                                        int genome_length, Random& random, std::uint64_t& next_id,
                                        std::span<const std::vector<double>> initial) {
  if (generation == 0) return first_generation(config.population, genome_length, initial, random, next_id);
  std::vector<Individual> sorted(population.begin(), population.end());
  sort_by_fitness(sorted);
  std::vector<Individual> children = breed(sorted, config, random, next_id);
  std::vector<Individual> next(std::make_move_iterator(sorted.begin()),
                               std::make_move_iterator(sorted.begin() + config.survivors));
  next.insert(next.end(), std::make_move_iterator(children.begin()), std::make_move_iterator(children.end()));
  return next;
}

}  // namespace bipedevo
