// The run's random engine.
#include "master/random.h"

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

TEST(Random, StateRoundTripsThroughText) {
  Random a(7);
  for (int i = 0; i < 10; ++i) a.uniform01();
  Random b = Random::from_state(a.state());
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.below(1000), b.below(1000));
  EXPECT_THROW(Random::from_state("not a state"), std::invalid_argument);
}

}  // namespace
}  // namespace bipedevo
