#include "master/worker_table.h"

#include <gtest/gtest.h>

#include "common/net/wire_codec.h"

namespace bipedevo {
namespace {

using Clock = WorkerTable::Clock;

TEST(WorkerTable, ServesWorkersWithFreeCreditRoundRobin) {
  WorkerTable table;
  const auto now = Clock::now();
  table.join("a", "host:1:1", 2, now);
  table.join("b", "host:2:1", 1, now);
  EXPECT_EQ(table.size(), 2u);
  EXPECT_EQ(table.pop_hungry(), "a");
  EXPECT_EQ(table.pop_hungry(), "b");
  EXPECT_FALSE(table.pop_hungry());
  table.find("b")->leases.insert(7);
  table.mark_hungry("b");  // no free credit: stays out
  table.mark_hungry("a");
  table.mark_hungry("a");  // once only
  EXPECT_EQ(table.pop_hungry(), "a");
  EXPECT_FALSE(table.pop_hungry());
  EXPECT_EQ(table.in_flight(), 1u);
}

TEST(WorkerTable, ARepeatedHelloHandsBackWhatTheConnectionHeld) {
  WorkerTable table;
  const auto now = Clock::now();
  EXPECT_TRUE(table.join("a", "host:1:1", 4, now).empty());
  table.find("a")->leases = {3, 4};
  table.find("a")->sent_settings("0123456789abcdef");
  const auto held = table.join("a", "host:1:1", 4, now);
  EXPECT_EQ(held, (std::set<std::uint64_t>{3, 4}));
  EXPECT_TRUE(table.find("a")->leases.empty());
  EXPECT_TRUE(table.find("a")->settings_sent.empty());  // the new connection needs the settings again
}

TEST(WorkerTable, RemovedWorkersLeaveTheHungryQueueAndReturnTheirLeases) {
  WorkerTable table;
  const auto now = Clock::now();
  table.join("a", "host:1:1", 2, now);
  table.join("b", "host:2:1", 2, now);
  table.find("a")->leases = {9};
  const auto removed = table.remove("a");
  ASSERT_TRUE(removed);
  EXPECT_EQ(removed->leases, (std::set<std::uint64_t>{9}));
  EXPECT_FALSE(table.remove("a"));
  EXPECT_EQ(table.pop_hungry(), "b");
  EXPECT_FALSE(table.pop_hungry());
}

TEST(WorkerTable, FindsTheSilent) {
  WorkerTable table;
  const auto now = Clock::now();
  table.join("old", "host:1:1", 1, now - std::chrono::seconds(10));
  table.join("new", "host:2:1", 1, now);
  EXPECT_EQ(table.silent_since(now - std::chrono::seconds(5)), std::vector<std::string>{"old"});
}

TEST(WorkerTable, ExcludesAProcessAcrossItsReconnections) {
  WorkerTable table;
  table.exclude("node7:1234:1");
  EXPECT_TRUE(table.excluded("node7:1234:2"));  // the same process, reconnected
  EXPECT_FALSE(table.excluded("node7:1235:1"));
}

TEST(WorkerTable, NamesTheSettingsAWorkerStillKeeps) {
  WorkerTable table;
  table.join("a", "host:1:1", 1, Clock::now());
  WorkerTable::Worker& worker = *table.find("a");
  for (std::size_t k = 0; k < wire::kSettingsKept; ++k) worker.sent_settings("s" + std::to_string(k));
  EXPECT_TRUE(worker.has_settings("s0"));
  worker.sent_settings("s0");  // sent again: newest
  worker.sent_settings("new");  // the oldest (s1) is forgotten, as the worker forgets it
  EXPECT_TRUE(worker.has_settings("s0"));
  EXPECT_FALSE(worker.has_settings("s1"));
  EXPECT_EQ(worker.settings_sent.size(), wire::kSettingsKept);
}

}  // namespace
}  // namespace bipedevo
