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
  // targets, the feet's clearance, each per leg (named as PlanLeg::name: the biped's left, right),
  // the joints by BodyPlan::axis_labels (AXES; none: the paper's legs' LEG_hip_roll, ...).
  static std::string header(const std::vector<std::string>& legs = {"left", "right"},
                            const std::vector<std::vector<std::string>>& axes = {});

 private:
  std::ofstream out_;
  int legs_ = 2;
  int joints_ = 3;
};

}  // namespace bipedevo
