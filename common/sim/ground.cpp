#include "common/sim/ground.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

#include "common/util/digest.h"

namespace bipedevo {
namespace {

// Boxes span the path sideways, wide enough for any veer the twist limit allows, and reach this
// far below their top's lowest neighbour: ODE's cylinder-box test finds no contact once a foot
// passes a box's bottom face.
constexpr double kBoxWidthUl = 1e3;
constexpr double kBoxRootUl = 1.0;
// Steps: the start's platform and the top step run this far beyond the staircase.
constexpr double kBeyondUl = 1e3;
// Bumps: the height grid's samples per wavelength, and how far it reaches sideways and behind.
constexpr int kSamplesPerWavelength = 6;
constexpr double kFieldHalfWidthUl = 10.0;
constexpr double kFieldBehindUl = 2.0;

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// A random height in [0, 1] for each point of the bump lattice, from the seed alone.
double lattice(int seed, long i, long j) {
  std::uint64_t state = static_cast<std::uint64_t>(seed) * 0x9e3779b97f4a7c15ULL ^
                        static_cast<std::uint64_t>(i) * 0xbf58476d1ce4e5b9ULL ^ static_cast<std::uint64_t>(j) * 0x94d049bb133111ebULL;
  return unit_interval(splitmix64(state));
}

// The bumps' height grid of `c`'s bump settings: made by `make` the first time, then shared (a
// world of bumps would otherwise spend ~0.8 ms of its evaluation building it). ODE only reads it.
std::shared_ptr<const std::vector<double>> bump_grid(
    const ModelConfig& c, const std::function<std::shared_ptr<const std::vector<double>>()>& make) {
  using Key = std::tuple<double, double, int, double, double>;
  static std::mutex lock;
  static std::map<Key, std::shared_ptr<const std::vector<double>>> grids;
  constexpr std::size_t kKept = 16;  // settings kept; a run uses one
  const Key key{c.bump_height_ul, c.bump_wavelength_ul, c.bump_seed, c.terrain_length_ul, c.terrain_first_ul};
  const std::lock_guard guard(lock);
  if (const auto found = grids.find(key); found != grids.end()) return found->second;
  if (grids.size() >= kKept) grids.clear();
  return grids[key] = make();
}

}  // namespace

Ground::Ground(const ModelConfig& config) : config_(&config) {
  ensure_ode_ready_for_this_thread();
  if (config.terrain != Terrain::kSteps) plane_.reset(dCreatePlane(nullptr, 0, 0, 1, 0));
  switch (config.terrain) {
    case Terrain::kSteps: build_steps(config); break;
    case Terrain::kBars: build_bars(config); break;
    case Terrain::kBumps: build_bumps(config); break;
    case Terrain::kFlat:
    case Terrain::kSlope: break;
  }
}

void Ground::add_box(double from_x, double length, double top, double bottom) {
  GeomHandle box(dCreateBox(nullptr, length, kBoxWidthUl, top - bottom));
  dGeomSetPosition(box.get(), from_x + length / 2, 0, (top + bottom) / 2);
  shapes_.boxes.push_back({Vec3{from_x + length / 2, 0, (top + bottom) / 2}, Vec3{length, kBoxWidthUl, top - bottom}});
  boxes_.push_back(std::move(box));
}

void Ground::build_bars(const ModelConfig& c) {
  for (int i = 0; i < c.bar_count; ++i) add_box(c.bar_first_ul + i * c.bar_spacing_ul, c.bar_depth_ul, c.bar_height_ul, -kBoxRootUl);
}

void Ground::build_steps(const ModelConfig& c) {
  const double bottom = std::min(0.0, c.step_count * c.step_height_ul) - kBoxRootUl;
  add_box(c.terrain_first_ul - kBeyondUl, kBeyondUl, 0, bottom);  // the start's platform
  for (int i = 0; i < c.step_count; ++i) {
    const double length = i + 1 < c.step_count ? c.step_length_ul : kBeyondUl;
    add_box(c.terrain_first_ul + i * c.step_length_ul, length, (i + 1) * c.step_height_ul, bottom);
  }
}

double Ground::bump(double x, double y) const {
  const ModelConfig& c = *config_;
  if (x <= c.terrain_first_ul) return 0;
  const double u = x / c.bump_wavelength_ul, v = y / c.bump_wavelength_ul;
  const auto i = static_cast<long>(std::floor(u)), j = static_cast<long>(std::floor(v));
  const double s = smoothstep(u - static_cast<double>(i)), t = smoothstep(v - static_cast<double>(j));
  const double near = lattice(c.bump_seed, i, j) * (1 - s) + lattice(c.bump_seed, i + 1, j) * s;
  const double far = lattice(c.bump_seed, i, j + 1) * (1 - s) + lattice(c.bump_seed, i + 1, j + 1) * s;
  // They rise from the flat over the first wavelength.
  const double ramp = smoothstep((x - c.terrain_first_ul) / c.bump_wavelength_ul);
  return c.bump_height_ul * ramp * (near * (1 - t) + far * t);
}

void Ground::build_bumps(const ModelConfig& c) {
  // ODE's heightfield is centred on its position with heights along its local y; turned a quarter
  // about x, its local y is the world's z and its local z the world's -y.
  const double step = c.bump_wavelength_ul / kSamplesPerWavelength;
  field_from_x_ = -kFieldBehindUl;
  const int columns = static_cast<int>(std::ceil((c.terrain_first_ul + c.terrain_length_ul - field_from_x_) / step)) + 1;
  const int rows = static_cast<int>(std::ceil(2 * kFieldHalfWidthUl / step)) + 1;
  field_to_x_ = field_from_x_ + (columns - 1) * step;
  field_half_width_ = (rows - 1) * step / 2;
  shapes_.columns = columns;
  shapes_.rows = rows;
  shapes_.x0 = field_from_x_;
  shapes_.y0 = field_half_width_;
  shapes_.dx = step;
  shapes_.dy = -step;
  shapes_.heights = bump_grid(c, [&] {
    auto heights = std::make_shared<std::vector<double>>(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
    for (int row = 0; row < rows; ++row) {
      for (int column = 0; column < columns; ++column) {
        (*heights)[static_cast<std::size_t>(row) * columns + column] = bump(shapes_.x0 + column * step, shapes_.y0 - row * step);
      }
    }
    return heights;
  });
  field_data_.reset(dGeomHeightfieldDataCreate());
  dGeomHeightfieldDataBuildDouble(field_data_.get(), shapes_.heights->data(), 0, field_to_x_ - field_from_x_,
                                  2 * field_half_width_, columns, rows, 1.0, 0.0, kBoxRootUl, 0);
  dGeomHeightfieldDataSetBounds(field_data_.get(), 0.0, c.bump_height_ul);
  field_.reset(dCreateHeightfield(nullptr, field_data_.get(), 1));
  dGeomSetPosition(field_.get(), (field_from_x_ + field_to_x_) / 2, 0, 0);
  dMatrix3 quarter;
  dRFromAxisAndAngle(quarter, 1, 0, 0, std::numbers::pi / 2);
  dGeomSetRotation(field_.get(), quarter);
}

void Ground::near(dGeomID geom, const std::function<void(dGeomID)>& touch) const {
  const ModelConfig& c = *config_;
  if (c.terrain == Terrain::kFlat || c.terrain == Terrain::kSlope) {
    touch(plane_.get());
    return;
  }
  dReal box[6];
  dGeomGetAABB(geom, box);
  const auto count = static_cast<long>(boxes_.size());
  const auto each = [&](long from, long to) {
    for (long i = std::max(0L, from); i <= std::min(count - 1, to); ++i) touch(boxes_[static_cast<std::size_t>(i)].get());
  };
  switch (c.terrain) {
    case Terrain::kBars:
      // Bar i spans [first + i spacing, first + i spacing + depth].
      touch(plane_.get());
      each(static_cast<long>(std::ceil((box[0] - c.bar_first_ul - c.bar_depth_ul) / c.bar_spacing_ul)),
           static_cast<long>(std::floor((box[1] - c.bar_first_ul) / c.bar_spacing_ul)));
      break;
    case Terrain::kSteps:
      // Box 0 is the platform, up to first; box i + 1 the step from first + i length.
      each(1 + static_cast<long>(std::floor((box[0] - c.terrain_first_ul) / c.step_length_ul)),
           1 + static_cast<long>(std::floor((box[1] - c.terrain_first_ul) / c.step_length_ul)));
      if (box[0] > c.terrain_first_ul + c.step_count * c.step_length_ul) each(count - 1, count - 1);
      break;
    case Terrain::kBumps:
      // The plane only where the geom reaches past the height grid.
      if (box[0] < field_from_x_ || box[1] > field_to_x_ || box[2] < -field_half_width_ || box[3] > field_half_width_) {
        touch(plane_.get());
      }
      touch(field_.get());
      break;
    default: break;
  }
}

double Ground::height(double x, double y) const {
  const ModelConfig& c = *config_;
  switch (c.terrain) {
    case Terrain::kSteps: {
      if (x < c.terrain_first_ul) return 0;
      const auto step = std::min<long>(c.step_count - 1, static_cast<long>(std::floor((x - c.terrain_first_ul) / c.step_length_ul)));
      return static_cast<double>(step + 1) * c.step_height_ul;
    }
    case Terrain::kBumps:
      return x >= field_from_x_ && x <= field_to_x_ && std::abs(y) <= field_half_width_ ? bump(x, y) : 0.0;
    default: return 0;
  }
}

Vec3 Ground::gravity(double g) const {
  if (config_->terrain != Terrain::kSlope) return {0, 0, -g};
  const double angle = config_->slope_deg * std::numbers::pi / 180;
  return {-g * std::sin(angle), 0, -g * std::cos(angle)};
}

}  // namespace bipedevo
