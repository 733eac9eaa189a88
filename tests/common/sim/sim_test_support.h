// What the simulation tests share: fixed commands, a trace recorder, a waist push, a genome.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/sim/evaluation.h"

namespace bipedevo::testing_support {

inline const Morphology kMidMorphology{.lower_leg_radius_ul = 0.1, .lower_leg_mass_um = 0.25, .upper_leg_radius_ul = 0.1,
                                .upper_leg_mass_um = 0.25, .waist_radius_ul = 0.1, .waist_mass_um = 0.25};

// Holds fixed desired angles.
struct FixedCommands final : CommandSource {
  JointTargets targets{};
  JointTargets commands(int, const BipedState&, MotorOutputs& outputs) override {
    outputs = {};
    return targets;
  }
};

struct Recorder final : TraceSink {
  std::vector<TraceRow> rows;
  void record(const TraceRow& row) override { rows.push_back(row); }
};

// Applies a force and torque to the waist from a given step on.
struct SteadyWaistPush final : StepHook {
  SteadyWaistPush(int from, Vec3 f, Vec3 t = {}) : from_step(from), force(f), torque(t) {}
  int from_step = 0;
  Vec3 force, torque;
  void before_step(int step, BipedWorld& world) override {
    if (step < from_step) return;
    world.push_waist(force);
    world.twist_waist(torque);
  }
};

// A knee bend commanded on a standing biped: how far the knee has gone after `steps`.

// A genome with varied weights whose evaluation survives a few hundred steps.
inline std::vector<double> test_genome(std::size_t length = 60) {
  std::vector<double> genes(length);
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = round_gene(std::sin(1.7 * static_cast<double>(i) + 0.3) * 0.8);
  return genes;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bipedevo::testing_support
