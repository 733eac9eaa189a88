// The per-step trace as CSV: a header, then one row per simulated step.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "common/sim/evaluation.h"

namespace bipedevo {

class TraceCsvWriter final : public TraceSink {
 public:
  // Throws std::runtime_error naming the path if it cannot be created.
  explicit TraceCsvWriter(const std::filesystem::path& path);
  void record(const TraceRow& row) override;

  // The header line (without newline): step,time,waist_*, joints, *_vel, contacts, feet, motors,
  // targets, the feet's clearance.
  static std::string header();

 private:
  std::ofstream out_;
};

}  // namespace bipedevo
