// A short, stable digest of a text (FNV-1a, 64 bit, 16 hex digits): fingerprints of settings
// and configurations, checksums of checkpoints; and splitmix64, a fully specified pseudo-random
// sequence (the same numbers on every machine and library). Not cryptographic.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace bipedevo {

inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ull;

// FNV-1a continued over more bytes: fnv1a(fnv1a(kFnv1aOffset, a), b) == fnv1a(kFnv1aOffset, a + b).
inline std::uint64_t fnv1a(std::uint64_t hash, std::string_view bytes) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

// The next number of the splitmix64 sequence whose state is `state` (advanced).
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A 64-bit number's top 53 bits as a double in [0, 1).
inline double unit_interval(std::uint64_t z) { return static_cast<double>(z >> 11) * 0x1.0p-53; }

inline std::string digest_hex(std::string_view text) {
  const std::uint64_t hash = fnv1a(kFnv1aOffset, text);
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

}  // namespace bipedevo
