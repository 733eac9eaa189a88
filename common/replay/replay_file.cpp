#include "common/replay/replay_file.h"

#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "common/sim/biped_model.h"

namespace bipedevo {
namespace viewer_assets {
extern const char kReplayScript[];
}  // namespace viewer_assets

namespace {

static_assert(std::endian::native == std::endian::little, "the payload's floats are little-endian");

nlohmann::json pose_json(const BodyPose& pose) {
  return {{"position", {pose.position.x, pose.position.y, pose.position.z}}, {"quaternion", pose.quaternion}};
}

constexpr std::array<const char*, 3> kJointNames{"hip roll", "hip pitch", "knee"};

}  // namespace

void ReplayRecorder::begin(const BipedWorld& world) {
  shapes_ = world.shapes();
  waist_height_ = world.state().waist.z;
  data_.clear();
}

void ReplayRecorder::record(const TraceRow& row) {
  const auto put = [this](double value) { data_.push_back(static_cast<float>(value)); };
  put(row.time_s);
  for (const BodyPose& pose : row.bodies) {
    put(pose.position.x);
    put(pose.position.y);
    put(pose.position.z);
    for (double q : pose.quaternion) put(q);
  }
  for (bool contact : row.state.contact) put(contact ? 1 : 0);
  for (const auto& side : row.state.angle_rad) for (double a : side) put(a);
  for (const auto& side : row.motor) for (double m : side) put(m);
}

std::size_t ReplayRecorder::frames() const { return data_.size() / kStride; }

std::string ReplayRecorder::payload(const nlohmann::json& about) const {
  nlohmann::json shapes = nlohmann::json::array();
  for (const GeomShape& s : shapes_) {
    nlohmann::json j = pose_json(s.offset);
    j["kind"] = s.kind == GeomShape::Kind::kCylinder ? "cylinder" : s.kind == GeomShape::Kind::kBox ? "box" : "sphere";
    j["body"] = s.body;
    if (s.kind == GeomShape::Kind::kBox) {
      j["sides"] = {s.sides.x, s.sides.y, s.sides.z};
    } else {
      j["radius"] = s.radius;
    }
    if (s.kind == GeomShape::Kind::kCylinder) j["length"] = s.length;
    j["foot"] = s.foot;
    j["side"] = s.side;
    shapes.push_back(std::move(j));
  }
  nlohmann::json joint_names = nlohmann::json::array();
  for (Side side : kSides) {
    for (LegJoint joint : kLegJoints) {
      joint_names.push_back(fmt::format("{} {}", side == Side::kLeft ? "left" : "right", kJointNames[static_cast<std::size_t>(joint)]));
    }
  }
  const nlohmann::json header = {
      {"format", "bipedevo-replay-1"},
      {"stride", kStride},
      {"bodies", kBodyCount},
      {"time_step_s", time_step_s_},
      {"waist_height", waist_height_},
      {"offsets", {{"time", 0}, {"bodies", 1}, {"contact", 1 + kBodyCount * 7}, {"angle", 3 + kBodyCount * 7},
                   {"motor", 9 + kBodyCount * 7}}},
      {"joint_names", joint_names},
      {"shapes", shapes},
      {"about", about}};
  const std::string text = header.dump();
  std::string out(4, '\0');
  const auto length = static_cast<std::uint32_t>(text.size());
  std::memcpy(out.data(), &length, 4);
  out += text;
  out.resize((out.size() + 3) / 4 * 4, ' ');
  out.append(reinterpret_cast<const char*>(data_.data()), data_.size() * sizeof(float));
  return out;
}

std::string base64_encode(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto n = (std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16) |
                   (std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8) | static_cast<unsigned char>(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(n >> shift) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    std::uint32_t n = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16;
    if (rest == 2) n |= std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += rest == 2 ? kAlphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string replay_html(const std::string& payload, const std::string& title) {
  std::string escaped_title;
  for (char c : title) {
    if (c == '<') escaped_title += "&lt;";
    else if (c == '&') escaped_title += "&amp;";
    else escaped_title += c;
  }
  return fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
      "style-src 'unsafe-inline'; img-src data: blob:\">\n"
      "<title>{}</title></head><body>\n<div id=\"replay\"></div>\n"
      "<script id=\"replay-data\" type=\"application/octet-stream\">{}</script>\n<script>{}</script>\n</body></html>\n",
      escaped_title, base64_encode(payload), replay_script());
}

const std::string& replay_script() {
  static const std::string script = viewer_assets::kReplayScript;
  return script;
}

nlohmann::json replay_about(const GenomeFile& genome, const EvaluationSettings& settings,
                            const EvaluationResult& result) {
  return {{"controller", to_string(settings.controller)},
          {"fitness", result.fitness},
          {"steps", result.steps},
          {"stop", to_string(result.stop)},
          {"origin", genome.origin},
          {"noise", settings.model.noisy_evaluation() ? "the first noisy trial is shown" : ""}};
}

std::string record_replay(const GenomeFile& genome, const EvaluationSettings& settings) {
  ReplayRecorder recorder(settings.model.time_step_s);
  const EvaluationResult result = evaluate_genome(genome.genes, settings, &recorder);
  return recorder.payload(replay_about(genome, settings, result));
}

}  // namespace bipedevo
