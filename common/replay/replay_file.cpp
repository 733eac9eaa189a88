#include "common/replay/replay_file.h"

#include <algorithm>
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

// The ground as the viewer draws it: the terrain's name, a slope's angle, its boxes and its
// height grid (heights in rows across the path, a row's columns along it).
nlohmann::json ground_json(const BipedWorld& world) {
  const ModelConfig& c = world.model().config;
  const GroundShapes& shapes = world.ground().shapes();
  nlohmann::json boxes = nlohmann::json::array();
  for (const auto& [centre, sides] : shapes.boxes) {
    boxes.push_back({{"position", {centre.x, centre.y, centre.z}}, {"sides", {sides.x, sides.y, sides.z}}});
  }
  nlohmann::json ground = {{"terrain", to_string(c.terrain)}, {"slope_deg", c.slope_deg}, {"boxes", boxes}};
  if (shapes.columns > 0) {
    ground["grid"] = {{"columns", shapes.columns}, {"rows", shapes.rows}, {"x0", shapes.x0}, {"y0", shapes.y0},
                      {"dx", shapes.dx}, {"dy", shapes.dy},
                      {"heights", std::vector<float>(shapes.heights->begin(), shapes.heights->end())}};
  }
  return ground;
}

}  // namespace

void ReplayRecorder::begin(const BipedWorld& world) {
  shapes_ = world.shapes();
  bodies_ = static_cast<int>(world.model().body.bodies.size());
  legs_ = world.model().legs();
  joints_ = world.model().leg_joints;
  leg_names_.clear();
  joint_names_.clear();
  const BodyPlan& body = world.model().body;
  for (int k = 0; k < body.leg_count(); ++k) {
    leg_names_.push_back(body.legs[static_cast<std::size_t>(k)].name());
    for (std::string name : body.axis_labels(k)) {
      std::replace(name.begin(), name.end(), '_', ' ');
      joint_names_.push_back(name);
    }
  }
  waist_height_ = world.state().waist.z;
  ground_ = ground_json(world);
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
  for (int i = 0; i < legs_; ++i) put(row.state.contact[i] ? 1 : 0);
  for (int i = 0; i < legs_; ++i) for (int a = 0; a < joints_; ++a) put(row.state.angle_rad[i][a]);
  for (int i = 0; i < legs_; ++i) for (int a = 0; a < joints_; ++a) put(row.motor[i][a]);
}

std::size_t ReplayRecorder::frames() const { return stride() > 0 ? data_.size() / stride() : 0; }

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
  const nlohmann::json joint_names = joint_names_;
  const nlohmann::json leg_names = leg_names_;
  const int contact = 1 + 7 * bodies_;
  const nlohmann::json header = {
      {"format", "bipedevo-replay-1"},
      {"stride", stride()},
      {"bodies", bodies_},
      {"legs", leg_names},
      {"time_step_s", time_step_s_},
      {"waist_height", waist_height_},
      {"offsets", {{"time", 0}, {"bodies", 1}, {"contact", contact}, {"angle", contact + legs_},
                   {"motor", contact + (1 + joints_) * legs_}}},
      {"joint_names", joint_names},
      {"shapes", shapes},
      {"ground", ground_},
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
