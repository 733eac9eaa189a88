// A replay of one evaluation: every body's pose per step, the feet's contacts, the joint angles
// and motor outputs, and the biped's geoms, packed as float32 frames behind a JSON header. A
// replay file is one HTML page with the viewer (three.js, bundled at build time) and that payload
// inside it: it opens from disk with no network at all. The dashboard serves the same payload.
//
// Payload: u32 little-endian length L, L bytes of JSON header, zero padding to a multiple of 4,
// then frames of header.stride float32 values: time, per body (position xyz, quaternion wxyz),
// per leg its contact (1/0), per leg its J joint angles, per leg its J motor outputs (the paper's
// leg: J = 3, roll, pitch, knee; header.joint_names names them, leg by leg); the biped's: 5 bodies,
// legs left and right, stride 50.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/sim/evaluation.h"

namespace bipedevo {

class ReplayRecorder final : public TraceSink {
 public:
  explicit ReplayRecorder(double time_step_s) : time_step_s_(time_step_s) {}
  void begin(const BipedWorld& world) override;
  void record(const TraceRow& row) override;
  [[nodiscard]] bool want_poses() const override { return true; }

  [[nodiscard]] std::size_t frames() const;
  // The payload described above; `about` (controller, fitness, steps, stop, origin) goes into
  // the header as "about".
  [[nodiscard]] std::string payload(const nlohmann::json& about) const;

  // Floats per frame: 1 + 7 per body + (1 + 2 J) per leg.
  [[nodiscard]] int stride() const { return 1 + 7 * bodies_ + (1 + 2 * joints_) * legs_; }

 private:
  double time_step_s_;
  int bodies_ = 0;
  int legs_ = 0;
  int joints_ = 3;  // per leg
  std::vector<std::string> leg_names_;
  std::vector<std::string> joint_names_;  // leg by leg
  std::vector<GeomShape> shapes_;
  double waist_height_ = 0;
  nlohmann::json ground_;  // the terrain as the viewer draws it
  std::vector<float> data_;
};

// The self-contained HTML page of a payload.
[[nodiscard]] std::string replay_html(const std::string& payload, const std::string& title);

// The viewer's script and the dashboard's (bundled by esbuild at build time, viewer/).
[[nodiscard]] const std::string& replay_script();

// Standard base64 (RFC 4648, with padding).
[[nodiscard]] std::string base64_encode(std::string_view bytes);

// The header's "about": what was evaluated and what came of it.
[[nodiscard]] nlohmann::json replay_about(const GenomeFile& genome, const EvaluationSettings& settings,
                                          const EvaluationResult& result);

// Evaluates `genome` under `settings` and returns its replay payload.
[[nodiscard]] std::string record_replay(const GenomeFile& genome, const EvaluationSettings& settings);

}  // namespace bipedevo
