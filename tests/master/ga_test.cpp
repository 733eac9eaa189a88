#include "master/ga.h"

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>


namespace bipedevo {
namespace {

// A population whose fitness is its index reversed: individual i has fitness n - i.
std::vector<Individual> ranked_population(int n, int length, Random& random) {
  std::uint64_t next_id = 0;
  std::vector<Individual> population = random_population(n, length, random, next_id);
  for (int i = 0; i < n; ++i) {
    population[i].result = EvaluationResult{.fitness = static_cast<double>(n - i), .steps = 1};
  }
  return population;
}

// Generation 0 seeded: the given genomes first, in order, then random ones drawn as an unseeded
// run draws its first; with none it is the paper's random generation.
TEST(FirstGeneration, SeededGenomesComeFirstThenRandomOnes) {
  Random unseeded(5), seeded(5);
  std::uint64_t unseeded_id = 0, seeded_id = 0;
  const auto random = random_population(6, 60, unseeded, unseeded_id);
  const std::vector<std::vector<double>> initial = {std::vector<double>(60, 0.5), std::vector<double>(60, -0.25)};
  const auto population = first_generation(8, 60, initial, seeded, seeded_id);
  ASSERT_EQ(population.size(), 8u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(population[i].genes, initial[i]);
    EXPECT_EQ(population[i].origin, Origin::kSeeded);
  }
  for (std::size_t i = 2; i < 8; ++i) {
    EXPECT_EQ(population[i].genes, random[i - 2].genes);
    EXPECT_EQ(population[i].origin, Origin::kRandom);
  }
  EXPECT_EQ(seeded_id, 8u);

  Random again(5);
  std::uint64_t again_id = 0;
  const auto plain = first_generation(6, 60, {}, again, again_id);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(plain[i].genes, random[i].genes);
  EXPECT_THROW(first_generation(1, 60, initial, again, again_id), std::invalid_argument);
}

TEST(Selection, BreedsFiftyCrossoverChildrenAndFiftyMutatedCopies) {
  Random random(3);
  const GaConfig config;
  const auto population = ranked_population(200, 60, random);
  std::uint64_t next_id = 200;
  const auto children = breed(population, config, random, next_id);
  ASSERT_EQ(children.size(), 100u);
  int crossover = 0, mutation = 0;
  for (const Individual& c : children) {
    crossover += c.origin == Origin::kCrossover;
    mutation += c.origin == Origin::kMutation;
    EXPECT_FALSE(c.result.has_value());
  }
  EXPECT_EQ(crossover, 50);
  EXPECT_EQ(mutation, 50);
  EXPECT_EQ(next_id, 300u);
}

TEST(Selection, TournamentOfThreePicksTheBestOfThreeUniformDraws) {
  // Over a pool ranked 0 (best) .. n-1, the winner's rank r has P(rank >= r) = ((n - r) / n)^3.
  Random random(11);
  const auto pool = ranked_population(100, 4, random);
  const int draws = 200000;
  std::vector<int> wins(100, 0);
  for (int i = 0; i < draws; ++i) ++wins[tournament(pool, 3, random)];
  for (int r : {0, 10, 50}) {
    int at_least = 0;
    for (int k = r; k < 100; ++k) at_least += wins[k];
    const double expected = std::pow((100.0 - r) / 100.0, 3);
    EXPECT_NEAR(static_cast<double>(at_least) / draws, expected, 0.01) << "rank " << r;
  }
  // Size 1 is a uniform draw: the worst wins about 1% of the time.
  int worst = 0;
  for (int i = 0; i < draws; ++i) worst += tournament(pool, 1, random) == 99;
  EXPECT_NEAR(static_cast<double>(worst) / draws, 0.01, 0.002);
}

TEST(Selection, ParentsComeOnlyFromTheHundredKept) {
  Random random(5);
  GaConfig config;
  config.mutations_per_genome = 0;  // children are then exact copies/recombinations
  config.mutate_crossover_children = false;
  const auto population = ranked_population(200, 60, random);
  std::set<std::vector<double>> kept;
  for (int i = 0; i < 100; ++i) kept.insert(population[i].genes);
  std::uint64_t next_id = 200;
  for (const Individual& child : breed(population, config, random, next_id)) {
    if (child.origin == Origin::kMutation) EXPECT_TRUE(kept.contains(child.genes));
  }
}

TEST(Crossover, OnePointKeepsPrefixAndSuffix) {
  const std::vector<double> a{1, 2, 3, 4, 5}, b{-1, -2, -3, -4, -5};
  auto [first, second] = one_point_crossover(a, b, 2);
  EXPECT_EQ(first, (std::vector<double>{1, 2, -3, -4, -5}));
  EXPECT_EQ(second, (std::vector<double>{-1, -2, 3, 4, 5}));
}

TEST(Mutation, AveragesSevenReplacementsPerGenome) {
  Random random(9);
  double total = 0;
  const int trials = 20000;
  for (int i = 0; i < trials; ++i) {
    std::vector<double> genes(60, 5.0);  // 5.0 is outside the gene range: replacements show
    const int count = mutate(genes, 7.0, random);
    int changed = 0;
    for (double g : genes) changed += g != 5.0;
    EXPECT_EQ(count, changed);
    total += count;
  }
  EXPECT_NEAR(total / trials, 7.0, 0.05);
}

TEST(Mutation, GenesStayInRangeWithTwoDecimals) {
  Random random(13);
  std::map<double, int> seen;
  for (int i = 0; i < 100000; ++i) {
    const double g = random.gene();
    ASSERT_GE(g, -1.0);
    ASSERT_LE(g, 1.0);
    ASSERT_DOUBLE_EQ(g, round_gene(g));
    ++seen[g];
  }
  EXPECT_EQ(seen.size(), 201u);  // every two-decimal value occurs
}

TEST(Ga, ValidatesThatTheSplitAddsUpToThePopulation) {
  GaConfig config;
  config.mutated_copies = 49;
  try {
    config.validate(60);
    FAIL() << "accepted a split of 199";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must equal the population (200)"), std::string::npos) << e.what();
  }
}

TEST(Ga, SameSeedGivesTheSamePopulations) {
  auto run = [](std::uint64_t seed) {
    Random random(seed);
    std::uint64_t next_id = 0;
    auto population = random_population(200, 60, random, next_id);
    for (std::size_t i = 0; i < population.size(); ++i) {
      // A deterministic stand-in fitness: the sum of the genes.
      double sum = 0;
      for (double g : population[i].genes) sum += g;
      population[i].result = EvaluationResult{.fitness = sum, .steps = 1};
    }
    sort_by_fitness(population);
    auto children = breed(population, GaConfig{}, random, next_id);
    std::vector<std::vector<double>> genomes;
    for (const auto& c : children) genomes.push_back(c.genes);
    return genomes;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

}  // namespace
}  // namespace bipedevo
