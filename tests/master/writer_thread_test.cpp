#include "master/writer_thread.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace bipedevo {
namespace {

using ::testing::ElementsAre;

TEST(WriterThread, RunsTasksOneAtATimeInTheOrderHandedOver) {
  std::vector<int> done;
  std::atomic<bool> overlapped = false;
  std::atomic<int> running = 0;
  {
    WriterThread writer;
    for (int i = 0; i < 5; ++i) {
      writer.run([&, i] {
        if (running.fetch_add(1) != 0) overlapped = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        done.push_back(i);
        running.fetch_sub(1);
      });
    }
    writer.wait();
    EXPECT_THAT(done, ElementsAre(0, 1, 2, 3, 4));
  }
  EXPECT_FALSE(overlapped);
}

TEST(WriterThread, TheCallerGoesOnWhileATaskRuns) {
  WriterThread writer;
  std::atomic<bool> release = false;
  std::atomic<bool> finished = false;
  writer.run([&] {
    while (!release) std::this_thread::yield();
    finished = true;
  });
  EXPECT_FALSE(finished);  // run() returned with the task still in hand
  release = true;
  writer.wait();
  EXPECT_TRUE(finished);
}

TEST(WriterThread, AFailedTaskThrowsAtTheNextWaitOrRunOnce) {
  WriterThread writer;
  writer.run([] { throw std::runtime_error("disk full"); });
  EXPECT_THAT([&] { writer.wait(); }, ::testing::ThrowsMessage<std::runtime_error>("disk full"));
  writer.wait();  // reported once

  writer.run([] { throw std::runtime_error("disk still full"); });
  bool ran = false;
  EXPECT_THAT([&] { writer.run([&] { ran = true; }); },
              ::testing::ThrowsMessage<std::runtime_error>("disk still full"));
  writer.wait();
  EXPECT_FALSE(ran);  // the task after a failure is not taken
}

TEST(WriterThread, DestructionFinishesTheTaskInHand) {
  std::atomic<bool> finished = false;
  {
    WriterThread writer;
    writer.run([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      finished = true;
    });
  }
  EXPECT_TRUE(finished);
}

TEST(WriterThread, CountsItsOwnCpuTime) {
  WriterThread writer;
  const double before = writer.cpu_seconds();
  writer.run([] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(30);
    volatile double x = 0;
    while (std::chrono::steady_clock::now() < until) x = x + 1;
  });
  writer.wait();
  EXPECT_GT(writer.cpu_seconds() - before, 0.005);
}

}  // namespace
}  // namespace bipedevo
