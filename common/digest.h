// A short, stable digest of a text (FNV-1a, 64 bit, 16 hex digits): fingerprints of settings
// and configurations, checksums of checkpoints. Not cryptographic.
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

inline std::string digest_hex(std::string_view text) {
  const std::uint64_t hash = fnv1a(kFnv1aOffset, text);
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

}  // namespace bipedevo
