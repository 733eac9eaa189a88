// The master's configuration: its one field list drives config.json both ways and the range checks.
#include "master/master_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "master/cmaes.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string error_of(const MasterConfig& config) {
  return testing_support::error_of([&] { config.validate(); });
}

TEST(MasterConfig, RoundTripsThroughConfigJson) {
  MasterConfig c;
  c.evaluation.controller = Controller::kGlobal;
  c.evaluation.steps = 5000;
  c.evaluation.model.time_step_s = 0.005;
  c.ga.seed = 9;
  c.ga.copy_source = CopySource::kPopulation;
  c.ga.mutate_crossover_children = false;
  c.bind = "ipc:///tmp/x.ipc";
  c.verify_fraction = 0.25;
  c.allow_null_workers = true;
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("ga").at("copy_source"), "population");
  EXPECT_EQ(j.at("service").at("bind"), "ipc:///tmp/x.ipc");
  EXPECT_FALSE(j.contains("out"));  // this session's, not the run's
  const MasterConfig back = master_config_from_json(j);
  EXPECT_EQ(to_json(back), j);
  EXPECT_EQ(results_fingerprint(back), results_fingerprint(c));
}

TEST(MasterConfig, ASearchsOwnSettingsTravelInItsSectionAndNowhereElse) {
  MasterConfig c;
  c.searches.of<CmaesConfig>("cmaes").sigma0 = 0.5;
  EXPECT_FALSE(to_json(c).contains("cmaes"));  // the GA runs: CMA-ES' settings are not the run's
  c.algorithm = "cmaes";
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("cmaes").at("algorithm"), "cmaes");
  EXPECT_EQ(j.at("cmaes").at("cmaes_sigma0"), 0.5);
  MasterConfig back = master_config_from_json(j);
  EXPECT_EQ(back.algorithm, "cmaes");
  EXPECT_EQ(back.searches.of<CmaesConfig>("cmaes"), c.searches.of<CmaesConfig>("cmaes"));
  const MasterConfig copy = back;  // a copy owns its own settings
  back.searches.of<CmaesConfig>("cmaes").sigma0 = 0.1;
  EXPECT_EQ(copy.searches.of<CmaesConfig>("cmaes").sigma0, 0.5);
  EXPECT_NE(results_fingerprint(back), results_fingerprint(copy));
  back.searches.of<CmaesConfig>("cmaes") = copy.searches.of<CmaesConfig>("cmaes");
  back.searches.of<CmaesConfig>("cmaes").evaluations = 99;  // the budget: a resume may raise it
  EXPECT_EQ(results_fingerprint(back), results_fingerprint(copy));
  nlohmann::json wrong = j;
  wrong["cmaes"]["cmaes_lambda"] = "many";
  EXPECT_THAT(testing_support::error_of([&] { (void)master_config_from_json(wrong); }),
              HasSubstr("cmaes_lambda must be an integer"));
  back.searches.of<CmaesConfig>("cmaes").sigma0 = 3;
  EXPECT_THAT(error_of(back), HasSubstr("--cmaes-sigma0 must be in [1e-06, 2], got 3"));
}

TEST(MasterConfig, FromJsonNamesAMissingOrMistypedField) {
  nlohmann::json j = to_json(MasterConfig{});
  j["ga"].erase("seed");
  try {
    (void)master_config_from_json(j);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("seed"));
  }
  j = to_json(MasterConfig{});
  j["steps"] = "many";
  try {
    (void)master_config_from_json(j);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("steps must be an integer"));
  }
}

TEST(MasterConfig, ValidationQuotesTheFlagTheRangeAndTheValue) {
  MasterConfig c;
  c.verify_fraction = 1.5;
  EXPECT_EQ(error_of(c), "--verify-fraction must be in [0, 1], got 1.5");
  c = MasterConfig{};
  c.local_threads = -1;
  EXPECT_EQ(error_of(c), "--local-threads must be in [0, 1024], got -1");
  c = MasterConfig{};
  c.heartbeat_timeout_ms = c.heartbeat_interval_ms;
  EXPECT_THAT(error_of(c), HasSubstr("at least twice the interval"));
  c = MasterConfig{};
  c.evaluation.model.evaluation_noise_resample = true;
  EXPECT_THAT(error_of(c), HasSubstr("--evaluation-noise-resample needs noise"));
  c.evaluation.model.evaluation_push_force = 40;
  EXPECT_EQ(error_of(c), "no error");
  c.evaluation.model.evaluation_noise_round = 3;
  EXPECT_THAT(error_of(c), HasSubstr("the master sets it each generation"));
  // The cut-off: 0 or at least 1, not with resampled noise, nor with copies from the population;
  // its threshold and speed are the master's to set.
  c = MasterConfig{};
  c.evaluation.model.evaluation_cutoff_factor = 0.5;
  EXPECT_THAT(error_of(c), HasSubstr("--evaluation-cutoff-factor must be 0 (off) or at least 1, got 0.5"));
  c.evaluation.model.evaluation_cutoff_factor = 2;
  EXPECT_EQ(error_of(c), "no error");
  c.ga.copy_source = CopySource::kPopulation;
  EXPECT_THAT(error_of(c), HasSubstr("--copy-source population"));
  c.ga.copy_source = CopySource::kSurvivors;
  c.evaluation.model.evaluation_push_force = 40;
  c.evaluation.model.evaluation_noise_resample = true;
  EXPECT_THAT(error_of(c), HasSubstr("cannot be used with --evaluation-noise-resample"));
  c.evaluation.model.evaluation_noise_resample = false;
  c.evaluation.model.evaluation_cutoff_speed_ul_per_step = 0.01;
  EXPECT_THAT(error_of(c), HasSubstr("set by the master each generation"));
  c = MasterConfig{};
  c.serve = true;
  c.initial_population = "elsewhere";
  EXPECT_THAT(error_of(c), HasSubstr("no generation 0 for --initial-population"));
  EXPECT_EQ(error_of(MasterConfig{}), "no error");
}

TEST(MasterConfig, ResultsFingerprintIgnoresTheServiceAndTheGenerationCount) {
  MasterConfig a, b;
  b.bind = "tcp://127.0.0.1:7000";
  b.ga.generations = 500;
  EXPECT_EQ(results_fingerprint(a), results_fingerprint(b));
  b.ga.seed = 2;
  EXPECT_NE(results_fingerprint(a), results_fingerprint(b));
}

// Named in config.json only when given; its file is read and checked against the controller.
TEST(MasterConfig, AnInitialPopulationIsRecordedOnlyWhenGivenAndItsFileIsChecked) {
  MasterConfig c;
  EXPECT_FALSE(to_json(c).contains("initial_population"));
  c.initial_population = "/nonexistent/run";
  EXPECT_THAT(testing_support::error_of([&] { read_initial_population(c); }),
              AllOf(HasSubstr("--initial-population /nonexistent/run"), HasSubstr("checkpoint refused")));
  c.initial_genes = {std::vector<double>(60, 0.5)};
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("initial_population").at("from"), "/nonexistent/run");
  EXPECT_EQ(master_config_from_json(j).initial_population, c.initial_population);
  MasterConfig other = c;
  other.initial_population = "/moved/run";  // the genomes name the seed, not where they were read
  EXPECT_EQ(results_fingerprint(c), results_fingerprint(other));
  other.initial_genes = {std::vector<double>(60, 0.25)};
  EXPECT_NE(results_fingerprint(c), results_fingerprint(other));
}

TEST(GaConfig, ProportionsFollowThePopulationAsInSectionFour) {
  GaConfig ga;
  ga.proportion_to(200);
  EXPECT_EQ(ga, GaConfig{});  // the paper's 100 / 25 / 50
  ga.proportion_to(20);
  EXPECT_EQ(ga.survivors, 10);
  EXPECT_EQ(ga.survivors + 2 * ga.crossover_pairs + ga.mutated_copies, 20);
  EXPECT_NO_THROW(ga.validate(60));
}

}  // namespace
}  // namespace bipedevo
