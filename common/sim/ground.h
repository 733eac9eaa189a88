// The ground a walk is on (the task's terrain, docs/MODEL.md "The task"): ODE geoms without
// bodies, built from the settings, and what the evaluation and the replay ask of them.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <ode/ode.h>

#include "common/sim/biped_model.h"
#include "common/sim/model_config.h"
#include "common/sim/ode_handle.h"

namespace bipedevo {

// The ground as the replay draws it: boxes (steps, bars) and a height grid (bumps), world frame.
struct GroundShapes {
  std::vector<std::pair<Vec3, Vec3>> boxes;  // centre, sides
  // The height grid: heights[row * columns + column] at (x0 + column dx, y0 + row dy).
  int columns = 0, rows = 0;
  double x0 = 0, y0 = 0, dx = 0, dy = 0;
  // Shared by every world of the same bump settings (computed once a process, ground.cpp).
  std::shared_ptr<const std::vector<double>> heights;
};

class Ground {
 public:
  explicit Ground(const ModelConfig& config);
  Ground(const Ground&) = delete;
  Ground& operator=(const Ground&) = delete;

  // Calls touch(ground) for every ground geom that may touch `geom` (by its box), the plane first.
  void near(dGeomID geom, const std::function<void(dGeomID)>& touch) const;
  // The ground's height under (x, y): what "fell" and a foot's clearance are measured from.
  [[nodiscard]] double height(double x, double y) const;
  // Gravity, world frame: on a slope it is tilted, the plane staying the ground (the same mechanics
  // as a tilted plane under upright gravity, in the slope's own frame).
  [[nodiscard]] Vec3 gravity(double g) const;
  [[nodiscard]] const GroundShapes& shapes() const { return shapes_; }

 private:
  void build_steps(const ModelConfig& c);
  void build_bars(const ModelConfig& c);
  void build_bumps(const ModelConfig& c);
  void add_box(double from_x, double length, double top, double bottom);
  [[nodiscard]] double bump(double x, double y) const;

  const ModelConfig* config_;
  GeomHandle plane_;                // none on steps: the start's platform is a box
  std::vector<GeomHandle> boxes_;   // along the path, nearest first
  HeightfieldDataHandle field_data_;
  GeomHandle field_;
  double field_from_x_ = 0, field_to_x_ = 0, field_half_width_ = 0;
  GroundShapes shapes_;
};

}  // namespace bipedevo
