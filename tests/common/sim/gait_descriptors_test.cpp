// The gait descriptors on synthetic walks with known answers, and on a real evaluation.
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <gtest/gtest.h>

#include "common/sim/gait_descriptors.h"
#include "tests/common/sim/sim_test_support.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

constexpr double kDt = 0.008;
constexpr double kLeg = 3.6;
constexpr int kPeriod = 50;  // rows per gait cycle

struct Walk {
  int rows = 2000;
  double hip_lag_rows = kPeriod / 2.0;  // the right hip behind the left
  int stance_rows = 30;                 // of each cycle, per foot
  double speed = 0.002;                 // ul per row, forward
  double sideways = 0;                  // ul per row
  double knee = -0.3;
  double waist = kLeg;
  bool rhythm = true;
};

GaitDescriptors describe(const Walk& w) {
  GaitRecorder recorder;
  for (int i = 0; i < w.rows; ++i) {
    TraceRow row{.step = i, .time_s = (i + 1) * kDt};
    BipedState& s = row.state;
    s.waist = {w.speed * i, w.sideways * i, i == 0 ? kLeg : w.waist};
    for (int side = 0; side < 2; ++side) {
      const double lag = side == 0 ? 0 : w.hip_lag_rows;
      s.angle_rad[side][1] = w.rhythm ? 0.3 * std::sin(2 * std::numbers::pi * (i - lag) / kPeriod) : 0.0;
      s.angle_rad[side][2] = w.knee;
      // The right foot's cycle starts half a cycle after the left's.
      const int phase = ((i + (side == 0 ? 0 : kPeriod / 2)) % kPeriod);
      s.contact[side] = !w.rhythm || phase < w.stance_rows;
      s.foot[side].x = w.speed * i;
    }
    recorder.record(row);
  }
  return recorder.descriptors();
}

double value(const GaitDescriptors& d, GaitDescriptor which) { return d[static_cast<std::size_t>(which)]; }

TEST(GaitDescriptors, AnAlternatingWalkHasTheNumbersItWasMadeWith) {
  const GaitDescriptors d = describe(Walk{});
  EXPECT_NEAR(value(d, GaitDescriptor::kPhaseLag), 180.0, 1e-9);
  // Each foot steps once per cycle: two steps per 50 rows of 8 ms.
  EXPECT_NEAR(value(d, GaitDescriptor::kStepFrequency), 2 / (kPeriod * kDt), 0.1);
  EXPECT_NEAR(value(d, GaitDescriptor::kStrideLength), 0.002 * kPeriod / kLeg, 1e-9);
  EXPECT_NEAR(value(d, GaitDescriptor::kDutyFactor), 0.6, 0.01);
  EXPECT_NEAR(value(d, GaitDescriptor::kKneeAngle), -0.3, 1e-12);
  EXPECT_NEAR(value(d, GaitDescriptor::kWaistHeight), 1.0, 1e-12);
  EXPECT_NEAR(value(d, GaitDescriptor::kVeer), 0.0, 1e-12);
}

TEST(GaitDescriptors, InPhaseHipsAFifthOfACycleApartACrouchAndAVeerAreMeasured) {
  EXPECT_NEAR(value(describe(Walk{.hip_lag_rows = 0}), GaitDescriptor::kPhaseLag), 0.0, 1e-9);
  EXPECT_NEAR(value(describe(Walk{.hip_lag_rows = 10}), GaitDescriptor::kPhaseLag), 72.0, 1e-9);
  const GaitDescriptors crouch = describe(Walk{.knee = -1.1, .waist = 0.7 * kLeg});
  EXPECT_NEAR(value(crouch, GaitDescriptor::kKneeAngle), -1.1, 1e-12);
  EXPECT_NEAR(value(crouch, GaitDescriptor::kWaistHeight), 0.7, 1e-12);
  EXPECT_NEAR(value(describe(Walk{.sideways = 0.0005}), GaitDescriptor::kVeer), 0.25, 1e-9);
}

TEST(GaitDescriptors, StandingStillDefinesNoRhythmNoStrideAndNoVeer) {
  const GaitDescriptors d = describe(Walk{.speed = 0, .rhythm = false});
  EXPECT_TRUE(std::isnan(value(d, GaitDescriptor::kPhaseLag)));
  EXPECT_TRUE(std::isnan(value(d, GaitDescriptor::kStrideLength)));
  EXPECT_TRUE(std::isnan(value(d, GaitDescriptor::kVeer)));
  EXPECT_EQ(value(d, GaitDescriptor::kStepFrequency), 0.0);
  EXPECT_EQ(value(d, GaitDescriptor::kDutyFactor), 1.0);
}

TEST(GaitDescriptors, NamesRoundTripAndAnUnknownOneIsNamed) {
  for (int i = 0; i < kGaitDescriptorCount; ++i) {
    const auto d = static_cast<GaitDescriptor>(i);
    EXPECT_EQ(gait_descriptor_from_string(to_string(d)), d);
  }
  const std::string error = testing_support::error_of([] { (void)gait_descriptor_from_string("cadence"); });
  EXPECT_NE(error.find("\"cadence\""), std::string::npos) << error;
  EXPECT_NE(error.find("phase_lag, step_frequency"), std::string::npos) << error;
}

TEST(GaitDescriptors, AskingForThemChangesNoResultAndTheTraceStillGetsEveryRow) {
  const std::vector<double> genes = testing_support::test_genome(static_cast<std::size_t>(layout_for(Controller::kDecoupled).genes()));
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 600};
  testing_support::Recorder plain, with;
  const EvaluationResult a = evaluate_genome(genes, settings, &plain);
  settings.descriptors = true;
  const EvaluationResult b = evaluate_genome(genes, settings, &with);
  EXPECT_FALSE(a.descriptors.has_value());
  ASSERT_TRUE(b.descriptors.has_value());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.fitness), std::bit_cast<std::uint64_t>(b.fitness));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(plain.rows.size(), with.rows.size());
  // What the descriptors say of the walk is what a recorder of the same rows says.
  GaitRecorder again;
  for (const TraceRow& row : with.rows) again.record(row);
  const GaitDescriptors expected = again.descriptors();
  for (int i = 0; i < kGaitDescriptorCount; ++i) {
    const double x = (*b.descriptors)[static_cast<std::size_t>(i)], y = expected[static_cast<std::size_t>(i)];
    EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << to_string(static_cast<GaitDescriptor>(i));
  }
}

}  // namespace
}  // namespace bipedevo
