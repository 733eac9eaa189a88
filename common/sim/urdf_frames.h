// The arithmetic of reading a URDF tree into a body plan, whose bodies start with the world's axes:
// vectors, inertias and shape attitudes of a turned link expressed in the world's axes, and rigidly
// joined masses combined. Every function leaves an unturned input's numbers as they are (bit for
// bit), so a file without rotations reads as it always has.
#pragma once

#include <array>
#include <optional>

#include <urdf_model/pose.h>

#include "common/sim/body_plan.h"

namespace bipedevo {

[[nodiscard]] inline Vec3 vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
[[nodiscard]] inline bool unrotated(const urdf::Rotation& r) { return r.x == 0 && r.y == 0 && r.z == 0 && r.w == 1; }

// -v, its zeros +0 (so that the text written and read back is the same).
[[nodiscard]] inline Vec3 flipped(const Vec3& v) { return {-v.x + 0.0, -v.y + 0.0, -v.z + 0.0}; }
[[nodiscard]] inline Vec3 scaled(const Vec3& v, double k) { return {k * v.x, k * v.y, k * v.z}; }

// A then B: the attitude of a frame turned by B within a frame turned by A.
[[nodiscard]] inline urdf::Rotation composed(const urdf::Rotation& a, const urdf::Rotation& b) {
  if (unrotated(b)) return a;
  if (unrotated(a)) return b;
  return a * b;
}

// V turned by R.
[[nodiscard]] Vec3 turned(const urdf::Rotation& r, const Vec3& v);

// An inertia (PlanMass's order: I11, I22, I33, I12, I13, I23) about axes turned by R from the
// world's, expressed about the world's: R I R^T.
[[nodiscard]] std::array<double, 6> turned(const urdf::Rotation& r, const std::array<double, 6>& inertia);

// A shape's attitude (URDF rpy, none: its link's axes) in a link turned by R, as rpy about the
// world's axes; none when both are unturned.
[[nodiscard]] std::optional<Vec3> turned(const urdf::Rotation& r, const std::optional<Vec3>& rpy);

// The inertia about a point D away from the centre of mass of M (parallel axes): I + M (|D|^2 E - D D^T).
[[nodiscard]] std::array<double, 6> shifted(const std::array<double, 6>& i, double m, const Vec3& d);

// BODY with a rigidly attached mass MASS (inertia about its own centre, the world's axes) whose
// centre is at CENTRE from the body's frame: one rigid body, its mass, centre and inertia combined exactly.
void merge_mass(PlanBody& body, const PlanMass& mass, const Vec3& centre);

}  // namespace bipedevo
