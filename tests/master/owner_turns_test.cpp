#include "master/owner_turns.h"

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

using Order = std::vector<std::uint64_t>;

OwnerTurns with(const std::vector<std::string>& owners) {
  OwnerTurns turns;
  for (std::size_t job = 0; job < owners.size(); ++job) turns.add(owners[job], job);
  return turns;
}

TEST(OwnerTurns, TheOwnerAfterTheOneServedLastGoesFirstAndEachOwnersJobsKeepTheirOrder) {
  OwnerTurns turns = with({"b", "a", "c", "a"});
  // Nobody served yet ("" is before every name): by owner, a's two jobs in their order.
  EXPECT_EQ(turns.order(), (Order{1, 3, 0, 2}));
  turns.served("a");
  EXPECT_EQ(turns.order(), (Order{0, 2, 1, 3}));  // b, c, then a
  turns.served("b");
  EXPECT_EQ(turns.order(), (Order{2, 1, 3, 0}));  // c, a, then b
  turns.served("c");
  EXPECT_EQ(turns.order(), (Order{1, 3, 0, 2}));  // round and round
}

TEST(OwnerTurns, OneOwnerOrNoneKeepsTheSubmissionOrder) {
  OwnerTurns turns;
  EXPECT_EQ(turns.order(), Order{});
  turns = with({"ga", "ga", "ga"});
  turns.served("ga");
  EXPECT_EQ(turns.order(), (Order{0, 1, 2}));
}

TEST(OwnerTurns, AnOwnerWhoLeftIsNoLongerWaitedFor) {
  OwnerTurns turns = with({"a", "z", "n", "m"});
  turns.served("m");
  turns.remove("m", 3);  // m's jobs are gone: those after it still come first
  EXPECT_EQ(turns.order(), (Order{2, 1, 0}));
  turns.remove("z", 1);
  turns.remove("z", 1);  // twice: nothing more
  EXPECT_EQ(turns.order(), (Order{2, 0}));
}

TEST(OwnerTurns, TheOfferStopsAtTheFirstJobThatTakesIt) {
  OwnerTurns turns = with({"b", "a", "c"});
  turns.served("a");
  std::vector<std::uint64_t> asked;
  EXPECT_TRUE(turns.offer([&](std::uint64_t job) {
    asked.push_back(job);
    return job == 2;
  }));
  EXPECT_EQ(asked, (Order{0, 2}));  // b declined, c took it
  EXPECT_FALSE(turns.offer([](std::uint64_t) { return false; }));
}

}  // namespace
}  // namespace bipedevo
