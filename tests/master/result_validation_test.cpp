// What the master accepts of a worker's result before the GA may see it.
#include "master/result_validation.h"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace bipedevo {
namespace {

using ::testing::HasSubstr;

wire::Result good() { return wire::Result{.genome_id = 7, .fitness = 1.5, .steps = 100, .stop = "fell"}; }

TEST(ResultValidation, AcceptsAWellFormedResult) {
  const Checked<EvaluationResult> checked = validate_result(good(), 2000);
  ASSERT_TRUE(checked);
  EXPECT_EQ(checked->fitness, 1.5);
  EXPECT_EQ(checked->steps, 100);
  EXPECT_EQ(checked->stop, StopReason::kFell);
  EXPECT_TRUE(checked.error.empty());
}

TEST(ResultValidation, RefusesEachKindOfBadResultNamingIt) {
  wire::Result r = good();
  r.error = "unknown settings";
  EXPECT_THAT(validate_result(r, 2000).error, HasSubstr("could not evaluate it: unknown settings"));
  r = good();
  r.stop = "flew";
  EXPECT_THAT(validate_result(r, 2000).error, HasSubstr("flew"));
  r = good();
  r.steps = 2001;
  EXPECT_EQ(validate_result(r, 2000).error, "2001 steps, requested 2000");
  r = good();
  r.steps = 0;
  EXPECT_FALSE(validate_result(r, 2000));
  r = good();
  r.fitness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validate_result(r, 2000).error, "fitness is not finite");
}

TEST(ResultValidation, GaitDescriptorsAreKeptWhenAskedForAndRequiredThen) {
  wire::Result r = good();
  r.descriptors = {180, 2.8, 0.18, 0.53, -0.19, 0.99, std::nan("")};
  const Checked<EvaluationResult> asked = validate_result(r, 2000, true);
  ASSERT_TRUE(asked) << asked.error;
  ASSERT_TRUE(asked->descriptors.has_value());
  EXPECT_EQ((*asked->descriptors)[0], 180);
  EXPECT_TRUE(std::isnan((*asked->descriptors)[6]));
  EXPECT_FALSE(validate_result(r, 2000)->descriptors.has_value());
  r.descriptors.pop_back();
  EXPECT_EQ(validate_result(r, 2000, true).error, "6 gait descriptors, asked for 7 (a worker older than them?)");
  r.descriptors.clear();
  EXPECT_THAT(validate_result(r, 2000, true).error, HasSubstr("0 gait descriptors"));
}

}  // namespace
}  // namespace bipedevo
