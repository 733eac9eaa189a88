#pragma once

namespace bipedevo::testing_support {
// A test that provokes `count` error log lines on purpose declares them here.
void expect_error_logs(int count);
}  // namespace bipedevo::testing_support
