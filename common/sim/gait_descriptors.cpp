#include "common/sim/gait_descriptors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace bipedevo {
namespace {

constexpr std::array<std::string_view, kGaitDescriptorCount> kNames{
    "phase_lag", "step_frequency", "stride_length", "duty_factor", "knee_angle", "waist_height", "veer"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Shorter runs of (no) contact are flicker, not a swing (a stance): criterion v2's MIN_PHASE_S.
constexpr double kMinPhaseS = 0.05;

double mean(std::span<const double> x) {
  double total = 0;
  for (double v : x) total += v;
  return total / static_cast<double>(x.size());
}

double dot(std::span<const double> a, std::span<const double> b) {
  double total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) total += a[i] * b[i];
  return total;
}

std::vector<double> centred(std::span<const double> x) {
  const double m = mean(x);
  std::vector<double> out(x.begin(), x.end());
  for (double& v : out) v -= m;
  return out;
}

// The period (rows) of the strongest autocorrelation peak after its first zero crossing, if that
// peak is above 0.2 (gait.py's dominant_period).
std::optional<int> dominant_period(std::span<const double> signal) {
  const std::size_t n = signal.size();
  if (n < 8) return std::nullopt;
  const std::vector<double> x = centred(signal);
  const double energy = dot(x, x);
  if (energy < 1e-12) return std::nullopt;
  // r[k]: the autocorrelation at lag k + 1, for lags 1 .. n / 2 - 1.
  std::vector<double> r(n / 2 - 1);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const std::size_t lag = k + 1;
    r[k] = dot(std::span<const double>(x).subspan(lag), std::span<const double>(x).first(n - lag)) / energy;
  }
  const auto negative = std::find_if(r.begin(), r.end(), [](double v) { return v < 0; });
  if (negative == r.end()) return std::nullopt;
  const std::size_t first = static_cast<std::size_t>(negative - r.begin());
  std::optional<std::size_t> best;
  for (std::size_t k = first + 1; k < r.size(); ++k) {
    if (r[k] >= 0 && (!best || r[k] > r[*best])) best = k;
  }
  if (!best || r[*best] <= 0.2) return std::nullopt;
  return static_cast<int>(*best + 1);
}

// The lag of B behind A as a share of PERIOD, in degrees [0, 360) (gait.py's phase_lag_degrees).
double phase_lag_degrees(std::span<const double> a, std::span<const double> b, int period) {
  const std::vector<double> a0 = centred(a);
  const std::vector<double> b0 = centred(b);
  const std::size_t n = a0.size();
  int best = 0;
  double best_r = -std::numeric_limits<double>::infinity();
  for (int lag = 0; lag < period; ++lag) {
    const auto l = static_cast<std::size_t>(lag);
    const double r = dot(std::span<const double>(a0).first(n - l), std::span<const double>(b0).subspan(l));
    if (r > best_r) {
      best_r = r;
      best = lag;
    }
  }
  return 360.0 * best / period;
}

// Contact without flicker: runs of no contact shorter than MIN_ROWS join the stances around them,
// then runs of contact shorter than MIN_ROWS join the swings around them (gait.py's debounced).
std::vector<bool> debounced(std::vector<bool> down, std::size_t min_rows) {
  for (bool value : {false, true}) {
    std::size_t i = 0;
    while (i < down.size()) {
      std::size_t j = i;
      while (j < down.size() && down[j] == down[i]) ++j;
      if (down[i] == value && j - i < min_rows && i > 0 && j < down.size()) {
        for (std::size_t k = i; k < j; ++k) down[k] = !value;
      }
      i = j;
    }
  }
  return down;
}

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace

std::string_view to_string(GaitDescriptor descriptor) { return kNames[static_cast<std::size_t>(descriptor)]; }

GaitDescriptor gait_descriptor_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (name == kNames[i]) return static_cast<GaitDescriptor>(i);
  }
  throw std::invalid_argument("unknown gait descriptor \"" + std::string(name) + "\" (known: " +
                              gait_descriptor_names() + ")");
}

std::string gait_descriptor_names() {
  std::string names;
  for (std::string_view name : kNames) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

void GaitRecorder::record(const TraceRow& row) {
  const BipedState& s = row.state;
  rows_.push_back(Row{.time_s = row.time_s, .waist_x = s.waist.x, .waist_y = s.waist.y, .waist_z = s.waist.z,
                      .hip_pitch = {s.angle_rad[0][1], s.angle_rad[1][1]},
                      .knee = {s.angle_rad[0][2], s.angle_rad[1][2]},
                      .foot_x = {s.foot[0].x, s.foot[1].x},
                      .contact = {s.contact[0], s.contact[1]}});
}

GaitDescriptors GaitRecorder::descriptors() const {
  GaitDescriptors out;
  out.fill(kNaN);
  const std::size_t rows = rows_.size();
  if (rows == 0) return out;
  const std::size_t half = rows / 2;
  const std::size_t tail = rows - half;
  const double leg = rows_[0].waist_z;
  const double dt = rows > 1 ? rows_[1].time_s - rows_[0].time_s : 0.0;
  auto set = [&](GaitDescriptor d, double value) { out[static_cast<std::size_t>(d)] = value; };

  std::array<std::vector<double>, 2> hips;
  for (std::size_t i = half; i < rows; ++i) {
    for (int side = 0; side < 2; ++side) hips[side].push_back(rows_[i].hip_pitch[side]);
  }
  if (const std::optional<int> period = dominant_period(hips[0])) {
    set(GaitDescriptor::kPhaseLag, phase_lag_degrees(hips[0], hips[1], *period));
  }

  const std::size_t min_rows = dt > 0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::nearbyint(kMinPhaseS / dt))) : 1;
  std::size_t steps = 0;
  double strides = 0, duty = 0;
  bool strides_defined = true;
  for (int side = 0; side < 2; ++side) {
    std::vector<bool> contact(rows);
    for (std::size_t i = 0; i < rows; ++i) contact[i] = rows_[i].contact[side];
    const std::vector<bool> down = debounced(std::move(contact), min_rows);
    std::vector<std::size_t> touchdowns;
    for (std::size_t i = std::max<std::size_t>(1, half); i < rows; ++i) {
      if (down[i] && !down[i - 1]) touchdowns.push_back(i);
    }
    steps += touchdowns.size();
    std::vector<double> lengths;
    for (std::size_t k = 1; k < touchdowns.size(); ++k) {
      lengths.push_back((rows_[touchdowns[k]].foot_x[side] - rows_[touchdowns[k - 1]].foot_x[side]) / leg);
    }
    if (lengths.empty()) strides_defined = false;
    strides += median(std::move(lengths)) / 2;
    duty += static_cast<double>(std::count(down.begin() + static_cast<std::ptrdiff_t>(half), down.end(), true)) /
            static_cast<double>(std::max<std::size_t>(1, tail)) / 2;
  }
  if (dt > 0) set(GaitDescriptor::kStepFrequency, static_cast<double>(steps) / (static_cast<double>(tail) * dt));
  if (strides_defined) set(GaitDescriptor::kStrideLength, strides);
  set(GaitDescriptor::kDutyFactor, duty);

  double knees = 0, waist = 0;
  for (int side = 0; side < 2; ++side) {
    for (std::size_t i = half; i < rows; ++i) knees += rows_[i].knee[side];
  }
  for (std::size_t i = half; i < rows; ++i) waist += rows_[i].waist_z;
  set(GaitDescriptor::kKneeAngle, knees / static_cast<double>(2 * tail));
  set(GaitDescriptor::kWaistHeight, waist / static_cast<double>(tail) / leg);
  const double forward = rows_.back().waist_x - rows_[half].waist_x;
  if (forward > 0) set(GaitDescriptor::kVeer, std::abs(rows_.back().waist_y - rows_[half].waist_y) / forward);
  return out;
}

void TraceFanOut::begin(const BipedWorld& world) {
  for (TraceSink* sink : sinks_) sink->begin(world);
}

void TraceFanOut::record(const TraceRow& row) {
  for (TraceSink* sink : sinks_) sink->record(row);
}

bool TraceFanOut::want_poses() const {
  return std::any_of(sinks_.begin(), sinks_.end(), [](const TraceSink* sink) { return sink->want_poses(); });
}

}  // namespace bipedevo
