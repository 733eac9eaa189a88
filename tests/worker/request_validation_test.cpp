// A worker checks every request before any work: settings, controller, steps, each genome.
#include "worker/request_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/util/digest.h"

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

wire::Request request_with(std::vector<wire::Genome> genomes) {
  const std::string model = nlohmann::json(ModelConfig{}).dump();
  return wire::Request{.run_id = "r", .controller = "decoupled", .steps = 100, .model_json = model,
                       .settings_id = digest_hex(model), .genomes = std::move(genomes)};
}

TEST(RequestValidation, AcceptsGoodGenomesWithTheRequestsSettings) {
  RequestValidator validator;
  const ValidatedRequest v = validator.validate(request_with({{1, std::vector<double>(60, 0.1)}}), "w");
  ASSERT_EQ(v.tasks.size(), 1u);
  EXPECT_TRUE(v.refused.empty());
  EXPECT_EQ(v.tasks[0].settings->steps, 100);
  EXPECT_EQ(v.tasks[0].settings->controller, Controller::kDecoupled);
}

TEST(RequestValidation, TheRequestSaysWhetherResultsCarryGaitDescriptors) {
  RequestValidator validator;
  wire::Request request = request_with({{1, std::vector<double>(60, 0.1)}});
  EXPECT_FALSE(validator.validate(request, "w").tasks.at(0).settings->descriptors);
  request.descriptors = true;
  EXPECT_TRUE(validator.validate(request, "w").tasks.at(0).settings->descriptors);
}

TEST(RequestValidation, ABadGenomeRefusesOnlyItself) {
  RequestValidator validator;
  const ValidatedRequest v =
      validator.validate(request_with({{1, std::vector<double>(59, 0.1)}, {2, std::vector<double>(60, 0.1)}}), "w");
  ASSERT_EQ(v.tasks.size(), 1u);
  EXPECT_EQ(v.tasks[0].genome_id, 2u);
  ASSERT_EQ(v.refused.size(), 1u);
  EXPECT_EQ(v.refused[0].genome_id, 1u);
  EXPECT_THAT(v.refused[0].error, HasSubstr("must have 60 genes"));
}

TEST(RequestValidation, SettingsNamedButNeverSentRefuseTheWholeRequest) {
  RequestValidator validator;
  wire::Request request = request_with({{1, std::vector<double>(60, 0.1)}});
  request.model_json.clear();
  const ValidatedRequest v = validator.validate(request, "w");
  EXPECT_TRUE(v.tasks.empty());
  ASSERT_EQ(v.refused.size(), 1u);
  EXPECT_THAT(v.refused[0].error, HasSubstr("unknown settings"));
  // Once sent, the digest alone names them.
  (void)validator.validate(request_with({}), "w");
  EXPECT_EQ(validator.validate(request, "w").tasks.size(), 1u);
}

TEST(RequestValidation, StepsOutsideTheirRangeAreRefused) {
  RequestValidator validator;
  wire::Request request = request_with({{1, std::vector<double>(60, 0.1)}});
  request.steps = 0;
  const ValidatedRequest v = validator.validate(request, "w");
  ASSERT_EQ(v.refused.size(), 1u);
  EXPECT_THAT(v.refused[0].error, HasSubstr("steps must be in [1, 10000000], got 0"));
}

}  // namespace
}  // namespace bipedevo
