#include "common/sim/trace_csv.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace bipedevo {
namespace {

constexpr std::array<const char*, 3> kJointNames{"hip_roll", "hip_pitch", "knee"};

}  // namespace

std::string TraceCsvWriter::header(const std::vector<std::string>& legs, const std::vector<std::vector<std::string>>& axes) {
  std::vector<std::vector<std::string>> labels = axes;
  if (labels.empty()) {
    for (const std::string& leg : legs) {
      std::vector<std::string>& own = labels.emplace_back();
      for (const char* joint : kJointNames) own.push_back(leg + "_" + joint);
    }
  }
  std::string h = "step,time,waist_sagittal,waist_lateral,waist_height,waist_heading,com_sagittal,com_lateral,com_height";
  const auto columns = [&](const char* suffix) {
    for (const auto& own : labels) {
      for (const std::string& axis : own) h += fmt::format(",{}{}", axis, suffix);
    }
  };
  columns("");
  columns("_vel");
  for (const std::string& leg : legs) h += fmt::format(",{}_contact", leg);
  for (const std::string& leg : legs) h += fmt::format(",{0}_foot_x,{0}_foot_y,{0}_foot_z", leg);
  columns("_motor");
  columns("_target");
  for (const std::string& leg : legs) h += fmt::format(",{}_foot_clearance", leg);
  return h;
}

TraceCsvWriter::TraceCsvWriter(const std::filesystem::path& path) : out_(path) {
  if (!out_) throw std::runtime_error(path.string() + ": cannot create trace file: " + std::strerror(errno));
}

void TraceCsvWriter::begin(const BipedWorld& world) {
  const BodyPlan& body = world.model().body;
  std::vector<std::string> legs;
  std::vector<std::vector<std::string>> axes;
  for (int k = 0; k < body.leg_count(); ++k) {
    legs.push_back(body.legs[static_cast<std::size_t>(k)].name());
    axes.push_back(body.axis_labels(k));
  }
  legs_ = static_cast<int>(legs.size());
  joints_ = world.model().leg_joints;
  out_ << header(legs, axes) << '\n';
}

void TraceCsvWriter::record(const TraceRow& row) {
  const BipedState& s = row.state;
  // {:.9g} keeps traces compact yet exact enough to compare runs bit for bit at 1e-9.
  std::string line = fmt::format("{},{:.6f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", row.step, row.time_s,
                                 s.waist.x, s.waist.y, s.waist.z, s.heading_rad, s.centre_of_mass.x,
                                 s.centre_of_mass.y, s.centre_of_mass.z);
  const int n = legs_;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < joints_; ++k) line += fmt::format(",{:.9g}", s.angle_rad[i][k]);
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < joints_; ++k) line += fmt::format(",{:.9g}", s.velocity_rad_s[i][k]);
  }
  for (int i = 0; i < n; ++i) line += s.contact[i] ? ",1" : ",-1";
  for (int i = 0; i < n; ++i) line += fmt::format(",{:.9g},{:.9g},{:.9g}", s.foot[i].x, s.foot[i].y, s.foot[i].z);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < joints_; ++k) line += fmt::format(",{:.9g}", row.motor[i][k]);
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < joints_; ++k) line += fmt::format(",{:.9g}", row.targets[i][k]);
  }
  for (int i = 0; i < n; ++i) line += fmt::format(",{:.9g}", s.foot_clearance[i]);
  out_ << line << '\n';
}

}  // namespace bipedevo
