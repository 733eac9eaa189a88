// CMA-ES: the strategy on functions whose optimum is known (so that its update is the
// textbook's, not merely one that runs), exact resume, and its refusals.
#include "master/cmaes.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/common/sim/sim_test_support.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;
using testing_support::error_of;

// Scores genomes by a function of their genes instead of a walk: the optimizer's test bench.
class FunctionEvaluator : public Evaluator {
 public:
  explicit FunctionEvaluator(std::function<double(std::span<const double>)> f) : f_(std::move(f)) {}
  std::vector<EvaluationResult> evaluate(std::span<const EvaluationTask> tasks, const EvaluationSettings&) override {
    std::vector<EvaluationResult> results;
    for (const EvaluationTask& task : tasks) results.push_back({.fitness = f_(task.genes), .steps = 1});
    count_ += tasks.size();
    return results;
  }
  JobId submit(std::span<const EvaluationTask>, const EvaluationSettings&, const std::string&) override {
    throw std::logic_error("not used");
  }
  std::vector<JobId> wait_finished(std::span<const JobId>) override { throw std::logic_error("not used"); }
  std::vector<EvaluationResult> take(JobId) override { throw std::logic_error("not used"); }
  EvaluatorCounters counters() const override { return {.evaluations_done = count_}; }

 private:
  std::function<double(std::span<const double>)> f_;
  std::uint64_t count_ = 0;
};

// Minus the squared distance to 0.3 in every gene, each axis weighted by `scale`^(i / (n - 1)).
double ellipsoid(std::span<const double> genes, double scale) {
  double sum = 0;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const double weight = std::pow(scale, static_cast<double>(i) / static_cast<double>(genes.size() - 1));
    sum += weight * (genes[i] - 0.3) * (genes[i] - 0.3);
  }
  return -sum;
}

class CmaesTest : public ::testing::Test {
 protected:
  std::filesystem::path root_ = std::filesystem::temp_directory_path() / ("bipedevo-cmaes-" + std::to_string(getpid()));
  MasterConfig config_;
  void SetUp() override {
    std::filesystem::remove_all(root_);
    config_.algorithm = "cmaes";
    config_.ga.seed = 7;
    config_.out = root_ / "run";
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  // The strategy's state after `evaluations` on the ellipsoid of `scale`.
  CmaesState solve(double scale, int evaluations) {
    config_.searches.of<CmaesConfig>("cmaes").evaluations = evaluations;
    ProgressBoard board;
    CmaesRun run(config_, board);
    FunctionEvaluator function([scale](std::span<const double> g) { return ellipsoid(g, scale); });
    run.run(function);
    return run.state();
  }
};

TEST_F(CmaesTest, SolvesTheSphereInSixtyGenes) {
  const CmaesState state = solve(1, 6'000);
  ASSERT_TRUE(state.best);
  EXPECT_GT(state.best->fitness(), -1e-6);  // from about -5 at the first mean
  EXPECT_LT(state.sigma, 0.01);               // the step shrank with the distance
}

TEST_F(CmaesTest, LearnsTheShapeOfAnEllipsoid) {
  const CmaesState state = solve(100, 4'000);
  // Covariance learning: the axis ratio grows towards the function's, sqrt(100) = 10 (2.0 after
  // these 4,000 evaluations; on the sphere it stays near 1), the longest axis along the genes
  // that weigh least (the first).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> axes(state.covariance);
  EXPECT_GT(std::sqrt(axes.eigenvalues().maxCoeff() / axes.eigenvalues().minCoeff()), 1.5);
  Eigen::Index longest = 0;
  axes.eigenvectors().col(axes.eigenvalues().size() - 1).cwiseAbs().maxCoeff(&longest);
  EXPECT_LT(longest, 15);
}

TEST_F(CmaesTest, ResumesExactly) {
  FunctionEvaluator function([](std::span<const double> g) { return ellipsoid(g, 10); });
  config_.searches.of<CmaesConfig>("cmaes").evaluations = 800;
  {
    ProgressBoard board;
    CmaesRun whole(config_, board);
    whole.run(function);
  }
  MasterConfig half = config_;
  half.out = root_ / "half";
  half.searches.of<CmaesConfig>("cmaes").evaluations = 400;
  {
    ProgressBoard board;
    CmaesRun first(half, board);
    first.run(function);
  }
  half.searches.of<CmaesConfig>("cmaes").evaluations = 800;
  half.resume = true;
  ProgressBoard board;
  CmaesRun second(half, board);
  second.run(function);
  for (const char* file : {"stats.csv", "cmaes.csv", "best.json", "checkpoint.json"}) {
    EXPECT_EQ(testing_support::read_file(config_.out / file), testing_support::read_file(half.out / file)) << file;
  }
}

TEST_F(CmaesTest, AnInjectedMigrantIsEvaluatedAsItIsAndPullsTheMeanItsWay) {
  config_.searches.of<CmaesConfig>("cmaes").lambda = 10;
  FunctionEvaluator sphere([](std::span<const double> g) { return ellipsoid(g, 1); });
  auto mean_distance_after_two = [&](bool inject) {
    std::filesystem::remove_all(config_.out);
    ProgressBoard board;
    CmaesRun run(config_, board);
    const Batch& first = run.ask();
    run.tell(sphere.evaluate(first.tasks, first.settings), sphere);
    const std::vector<double> optimum(first.tasks.front().genes.size(), 0.3);
    if (inject) run.immigrate(nlohmann::json::array({{{"genes", optimum}}}));
    const Batch& second = run.ask();
    EXPECT_EQ(std::ranges::equal(second.tasks.back().genes, optimum), inject);  // the last sample's place
    run.tell(sphere.evaluate(second.tasks, second.settings), sphere);
    if (inject) EXPECT_EQ(run.state().best->fitness(), 0.0);  // the optimum itself, evaluated
    return (run.state().mean.array() - 0.3).matrix().norm();
  };
  EXPECT_LT(mean_distance_after_two(true), mean_distance_after_two(false));
}

TEST_F(CmaesTest, RefusesWhatItCannotRun) {
  auto error = [&](auto change) {
    MasterConfig c = config_;
    change(c);
    return error_of([&] { c.validate(); });
  };
  EXPECT_THAT(error([](MasterConfig& c) { c.searches.of<CmaesConfig>("cmaes").lambda = 1; }), HasSubstr("--cmaes-lambda must be 0"));
  EXPECT_THAT(error([](MasterConfig& c) { c.islands = {.count = 2, .migrants = 0}; }), HasSubstr("moves nothing"));
  EXPECT_EQ(error([](MasterConfig& c) { c.islands.count = 2; }), "no error");  // islands exchanging samples
  EXPECT_THAT(error([](MasterConfig& c) { c.checkpoint_interval_s = 60; }),
              HasSubstr("cannot be used with --checkpoint-interval-s"));
  EXPECT_THAT(error([](MasterConfig& c) { c.searches.of<CmaesConfig>("cmaes").sigma0 = -1; }), HasSubstr("cmaes-sigma0"));
  EXPECT_THAT(error([](MasterConfig& c) { c.algorithm = "cma"; }),
              HasSubstr("--algorithm must be one of ga, map-elites, cmaes"));
}

}  // namespace
}  // namespace bipedevo
