// The master's one source of randomness: a seeded engine passed by reference to every GA
// operator, saved whole in the checkpoint. Distributions are written out here (not std::'s,
// whose algorithms the standard leaves open) so that a seed means the same run everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

namespace bipedevo {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform integer in [0, n), n >= 1 (rejection sampling: no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x;
    do x = engine_(); while (x >= limit);
    return x % n;
  }
  // Standard normal (Box-Muller on two uniforms; the second value is not kept, so the state
  // is the engine's alone).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]: log defined
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // A gene: uniform over the 201 two-decimal values in [-1.00, 1.00].
  double gene() { return static_cast<double>(static_cast<std::int64_t>(below(201)) - 100) / 100.0; }

  // The engine's full state as text, and back (checkpoints). from_state throws
  // std::invalid_argument on text that is not an engine state.
  [[nodiscard]] std::string state() const;
  static Random from_state(const std::string& text);

  friend bool operator==(const Random& a, const Random& b) { return a.engine_ == b.engine_; }

 private:
  Random() = default;
  std::mt19937_64 engine_;
};

}  // namespace bipedevo
