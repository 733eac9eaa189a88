// The one wrapper around spdlog: a named logger per program, set up in main.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

namespace bipedevo::log {

// Creates the program's logger (stderr, "[time] [name] [level] text") and makes it the default.
void init(const std::string& program, spdlog::level::level_enum level = spdlog::level::info);

// The program's logger (a default one if init was not called, e.g. in library tests).
std::shared_ptr<spdlog::logger> get();

// Parses "trace|debug|info|warn|error|off"; throws std::invalid_argument otherwise.
spdlog::level::level_enum level_from_string(const std::string& text);

}  // namespace bipedevo::log

namespace bipedevo::log {

// For per-message warnings: true for the first `burst` calls, then for every `every`-th.
// Safe to share between threads.
class Throttle {
 public:
  explicit Throttle(std::uint64_t burst = 20, std::uint64_t every = 1000) : burst_(burst), every_(every) {}
  bool allow() {
    const std::uint64_t n = ++count_;
    return n <= burst_ || n % every_ == 0;
  }
  [[nodiscard]] std::uint64_t count() const { return count_; }

 private:
  std::uint64_t burst_, every_;
  std::atomic<std::uint64_t> count_{0};
};

}  // namespace bipedevo::log
