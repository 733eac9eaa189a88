// The per-step trace as CSV: a header, then one row per simulated step.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/sim/evaluation.h"

namespace bipedevo {

class TraceCsvWriter final : public TraceSink {
 public:
  // Throws std::runtime_error naming the path if it cannot be created.
  explicit TraceCsvWriter(const std::filesystem::path& path);
  // Writes the header, with the world's legs.
  void begin(const BipedWorld& world) override;
  void record(const TraceRow& row) override;

  // The header line (without newline): step,time,waist_*, joints, *_vel, contacts, feet, motors,
  // targets, the feet's clearance, each per leg (named as PlanLeg::name: the biped's left, right).
  static std::string header(const std::vector<std::string>& legs = {"left", "right"});

 private:
  std::ofstream out_;
  int legs_ = 2;
};

}  // namespace bipedevo
