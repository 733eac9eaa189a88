// FNV-1a and splitmix64.
#include "common/util/digest.h"

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

// splitmix64's published sequence from state 0, and its unit interval: the noise and the
// verification sample are the same numbers on every machine.
TEST(Digest, Splitmix64GivesItsKnownSequence) {
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafull);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454full);
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(~0ull), 1.0);
}

}  // namespace
}  // namespace bipedevo
