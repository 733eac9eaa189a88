#include "tools/open_loop.h"

#include <cmath>
#include <numbers>

namespace bipedevo {

JointTargets OpenLoopSource::commands(int step, const BipedState& /*state*/, MotorOutputs& outputs) {
  const double phase = 2 * std::numbers::pi * pattern_.frequency_hz * step * dt_;
  const double rock = pattern_.roll_amplitude_rad * std::sin(phase);
  const double scissor = pattern_.pitch_amplitude_rad * std::sin(phase + pattern_.pitch_phase_rad);
  JointTargets t{};
  t[0] = {rock, scissor, pattern_.knee_rad};
  t[1] = {-rock, -scissor, pattern_.knee_rad};
  outputs = {};
  return t;
}

void ContactCounter::record(const TraceRow& row) {
  const bool left = row.state.contact[0];
  const bool right = row.state.contact[1];
  if (left == right) return;
  const int single = left ? 0 : 1;
  if (last_single >= 0 && single != last_single) ++single_support_alternations;
  last_single = single;
}

}  // namespace bipedevo
