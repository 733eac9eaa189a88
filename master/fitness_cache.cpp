#include "master/fitness_cache.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/util/digest.h"
#include "common/sim/genome.h"

namespace bipedevo {
namespace {

// File: this magic, then fixed-size entries: the genes as signed hundredths (1 byte each), the
// fitness (8 bytes), steps (4 bytes) and stop reason (1 byte), little-endian as on the host.
constexpr std::string_view kMagic = "bipedevo-fitness-cache-1\n";

std::size_t entry_bytes(int genome_length) { return static_cast<std::size_t>(genome_length) + 8 + 4 + 1; }

std::runtime_error fail(const std::filesystem::path& path, const std::string& why) {
  return std::runtime_error("fitness cache " + path.string() + ": " + why);
}

}  // namespace

FitnessCache::FitnessCache(std::filesystem::path path, int genome_length)
    : path_(std::move(path)), genome_length_(genome_length) {
  mark_.digest = kFnv1aOffset;
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out << kMagic;
  if (!out) throw fail(path_, std::string("cannot write: ") + std::strerror(errno));
  out.close();
  open_for_append();
}

FitnessCache::FitnessCache(std::filesystem::path path, int genome_length, const Mark& mark)
    : path_(std::move(path)), genome_length_(genome_length) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw fail(path_, "missing (the checkpoint says it holds " + std::to_string(mark.entries) + " entries)");
  std::string magic(kMagic.size(), '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (!in || magic != kMagic) throw fail(path_, "not a bipedevo fitness cache");
  const std::size_t size = entry_bytes(genome_length_);
  std::string entry(size, '\0');
  mark_.digest = kFnv1aOffset;
  for (std::uint64_t n = 0; n < mark.entries; ++n) {
    in.read(entry.data(), static_cast<std::streamsize>(size));
    if (!in) throw fail(path_, "truncated: " + std::to_string(n) + " entries, the checkpoint says " +
                                   std::to_string(mark.entries));
    mark_.digest = fnv1a(mark_.digest, entry);
    EvaluationResult result;
    const char* p = entry.data() + genome_length_;
    std::memcpy(&result.fitness, p, 8);
    std::int32_t steps = 0;
    std::memcpy(&steps, p + 8, 4);
    result.steps = steps;
    const auto stop = static_cast<unsigned char>(p[12]);
    if (stop >= kStopReasonCount) throw fail(path_, "entry " + std::to_string(n) + " has an unknown stop reason");
    result.stop = static_cast<StopReason>(stop);
    map_.emplace(entry.substr(0, static_cast<std::size_t>(genome_length_)), result);
  }
  mark_.entries = mark.entries;
  if (mark_.digest != mark.digest) throw fail(path_, "digest mismatch: the file is corrupt");
  // Drop what an interrupted generation appended after the checkpoint.
  std::error_code error;
  std::filesystem::resize_file(path_, kMagic.size() + mark.entries * size, error);
  if (error) throw fail(path_, "cannot truncate: " + error.message());
  open_for_append();
}

FitnessCache::~FitnessCache() {
  if (file_ != nullptr) std::fclose(file_);
}

void FitnessCache::open_for_append() {
  file_ = std::fopen(path_.c_str(), "ab");
  if (file_ == nullptr) throw fail(path_, std::string("cannot open: ") + std::strerror(errno));
}

std::optional<std::string> FitnessCache::key(std::span<const double> genes) const {
  if (static_cast<int>(genes.size()) != genome_length_) return std::nullopt;
  std::string k(genes.size(), '\0');
  for (std::size_t i = 0; i < genes.size(); ++i) {
    // Only the exact double round_gene() makes of a hundredth: then equal keys mean equal genes.
    if (!(std::abs(genes[i]) <= 1) || round_gene(genes[i]) != genes[i]) return std::nullopt;
    k[i] = static_cast<char>(static_cast<signed char>(std::lround(genes[i] * 100.0)));
  }
  return k;
}

std::optional<EvaluationResult> FitnessCache::find(std::span<const double> genes) const {
  const auto k = key(genes);
  if (!k) return std::nullopt;
  const auto it = map_.find(*k);
  if (it == map_.end()) return std::nullopt;
  return it->second;
}

void FitnessCache::insert(std::span<const double> genes, const EvaluationResult& result) {
  auto k = key(genes);
  if (!k || !map_.emplace(*k, result).second) return;
  std::string entry = *k;
  entry.append(reinterpret_cast<const char*>(&result.fitness), 8);
  const auto steps = static_cast<std::int32_t>(result.steps);
  entry.append(reinterpret_cast<const char*>(&steps), 4);
  entry.push_back(static_cast<char>(result.stop));
  pending_ += entry;
}

FitnessCache::Sealed FitnessCache::seal() {
  mark_.entries += pending_.size() / entry_bytes(genome_length_);
  mark_.digest = fnv1a(mark_.digest, pending_);
  Sealed sealed{.entries = std::move(pending_), .mark = mark_};
  pending_.clear();
  return sealed;
}

void FitnessCache::append(const std::string& entries) {
  if (entries.empty()) return;
  if (std::fwrite(entries.data(), 1, entries.size(), file_) != entries.size() || std::fflush(file_) != 0 ||
      ::fsync(::fileno(file_)) != 0) {
    throw fail(path_, std::string("cannot write: ") + std::strerror(errno));
  }
}

FitnessCache::Mark FitnessCache::flush() {
  const Sealed sealed = seal();
  append(sealed.entries);
  return sealed.mark;
}

}  // namespace bipedevo
