// An open-loop gait pattern: lateral rocking on the hip rolls plus a fore-aft scissor on the
// hip pitches, sinusoids of one frequency. It shows what the body can do without a network
// (the "can it walk at all" test and tools/open_loop_search) and is never used in evolution.
#pragma once

#include "common/sim/evaluation.h"

namespace bipedevo {

struct OpenLoopPattern {
  double frequency_hz = 1.0;
  double roll_amplitude_rad = 0.1;   // left roll = +A sin, right roll = -A sin (rocking)
  double pitch_amplitude_rad = 0.2;  // left pitch = +B sin(. + phase), right = -B sin(. + phase)
  double pitch_phase_rad = 0.0;
  double knee_rad = 0.0;             // both knees held here
};

class OpenLoopSource final : public CommandSource {
 public:
  OpenLoopSource(const OpenLoopPattern& pattern, double time_step_s) : pattern_(pattern), dt_(time_step_s) {}
  JointTargets commands(int step, const BipedState& state, MotorOutputs& outputs) override;

 private:
  OpenLoopPattern pattern_;
  double dt_;
};

// Gait counts from a trace, for the open-loop checks.
struct ContactCounter final : TraceSink {
  int single_support_alternations = 0;  // single support changing side (L-only <-> R-only)
  int last_single = -1;                 // 0 left, 1 right, -1 none yet
  void record(const TraceRow& row) override;
};

}  // namespace bipedevo
