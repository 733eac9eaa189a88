// What kind of gait a walk is, in a few numbers (docs/MODEL.md, "Gait descriptors"): measured
// over the second half of the evaluated walk, as python/bipedevo/studies/gait.py measures the same trace.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/sim/evaluation.h"

namespace bipedevo {

enum class GaitDescriptor {
  kPhaseLag,       // right hip pitch behind the left's, degrees in [0, 360); 180 is anti-phase
  kStepFrequency,  // steps of both feet per second
  kStrideLength,   // a foot's forward travel from one step to its next, in leg lengths (the two feet's mean)
  kDutyFactor,     // share of the time a foot is down (the two feet's mean)
  kKneeAngle,      // mean knee angle, rad (0 straight, negative bent)
  kWaistHeight,    // mean waist height as a share of its height at the start
  kVeer,           // sideways travel per forward travel
};
// GaitDescriptors (evaluation.h) holds one per GaitDescriptor, in this order; NaN where a walk does
// not define one (no rhythm, no step, no forward progress).

[[nodiscard]] std::string_view to_string(GaitDescriptor descriptor);
// Throws std::invalid_argument naming the unknown name and the known ones.
[[nodiscard]] GaitDescriptor gait_descriptor_from_string(std::string_view name);
// "phase_lag, step_frequency, ..." for help texts and errors.
[[nodiscard]] std::string gait_descriptor_names();

// Records what the descriptors need of every row of a walk.
class GaitRecorder final : public TraceSink {
 public:
  void record(const TraceRow& row) override;
  // The descriptors of the rows recorded so far.
  [[nodiscard]] GaitDescriptors descriptors() const;

 private:
  struct Row {
    double time_s;
    double waist_x, waist_y, waist_z;
    std::array<double, 2> hip_pitch, knee, foot_x;
    std::array<bool, 2> contact;
  };
  std::vector<Row> rows_;
};

// Several sinks fed the same rows, in the order added.
class TraceFanOut final : public TraceSink {
 public:
  void add(TraceSink& sink) { sinks_.push_back(&sink); }
  [[nodiscard]] bool empty() const { return sinks_.empty(); }
  void begin(const BipedWorld& world) override;
  void record(const TraceRow& row) override;
  [[nodiscard]] bool want_poses() const override;

 private:
  std::vector<TraceSink*> sinks_;
};

}  // namespace bipedevo
