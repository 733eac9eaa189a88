// Test main: any error-level log line during a test fails that test (house rule), unless the
// test expects it and says so with ExpectedErrorLogs.
#include <atomic>
#include <mutex>

#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>

#include "common/util/logging.h"
#include "tests/expected_errors.h"

namespace {

std::atomic<int> g_error_logs{0};
std::atomic<int> g_expected_error_logs{0};

class ErrorCountingSink final : public spdlog::sinks::base_sink<std::mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (msg.level >= spdlog::level::err) ++g_error_logs;
  }
  void flush_() override {}
};

class FailOnErrorLogs final : public testing::EmptyTestEventListener {
  void OnTestStart(const testing::TestInfo&) override {
    g_error_logs = 0;
    g_expected_error_logs = 0;
  }
  void OnTestEnd(const testing::TestInfo& info) override {
    if (g_error_logs > g_expected_error_logs) {
      ADD_FAILURE() << info.name() << " logged " << g_error_logs.load() << " unexpected error line(s)";
    }
  }
};

}  // namespace

namespace bipedevo::testing_support {
void expect_error_logs(int count) { g_expected_error_logs += count; }
}  // namespace bipedevo::testing_support

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  bipedevo::log::init("test", spdlog::level::warn);
  bipedevo::log::get()->sinks().push_back(std::make_shared<ErrorCountingSink>());
  testing::UnitTest::GetInstance()->listeners().Append(new FailOnErrorLogs);
  return RUN_ALL_TESTS();
}
