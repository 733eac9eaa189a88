#include "master/owner_turns.h"

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

using Order = std::vector<std::size_t>;

TEST(OwnerTurns, TheOwnerAfterTheOneServedLastGoesFirstAndEachOwnersJobsKeepTheirOrder) {
  OwnerTurns turns;
  const std::vector<std::string> owners{"b", "a", "c", "a"};
  // Nobody served yet ("" is before every name): by owner, a's two jobs in their order.
  EXPECT_EQ(turns.order(owners), (Order{1, 3, 0, 2}));
  turns.served("a");
  EXPECT_EQ(turns.order(owners), (Order{0, 2, 1, 3}));  // b, c, then a
  turns.served("b");
  EXPECT_EQ(turns.order(owners), (Order{2, 1, 3, 0}));  // c, a, then b
  turns.served("c");
  EXPECT_EQ(turns.order(owners), (Order{1, 3, 0, 2}));  // round and round
}

TEST(OwnerTurns, OneOwnerOrNoneKeepsTheSubmissionOrder) {
  OwnerTurns turns;
  EXPECT_EQ(turns.order({}), Order{});
  turns.served("ga");
  EXPECT_EQ(turns.order({"ga", "ga", "ga"}), (Order{0, 1, 2}));
}

TEST(OwnerTurns, AnOwnerWhoLeftIsNoLongerWaitedFor) {
  OwnerTurns turns;
  turns.served("m");  // m's jobs are gone: those after it still come first
  EXPECT_EQ(turns.order({"a", "z", "n"}), (Order{2, 1, 0}));
}

}  // namespace
}  // namespace bipedevo
