#include "common/sim/urdf_frames.h"

namespace bipedevo {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

Matrix matrix(const urdf::Rotation& r) {
  const double x = r.x, y = r.y, z = r.z, w = r.w;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

}  // namespace

Vec3 turned(const urdf::Rotation& r, const Vec3& v) {
  if (unrotated(r)) return v;
  return vec(r * urdf::Vector3(v.x, v.y, v.z));
}

std::array<double, 6> turned(const urdf::Rotation& r, const std::array<double, 6>& i) {
  if (unrotated(r)) return i;
  const Matrix m = matrix(r);
  const Matrix inertia{{{i[0], i[3], i[4]}, {i[3], i[1], i[5]}, {i[4], i[5], i[2]}}};
  Matrix out{};
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t b = 0; b < 3; ++b) {
      for (std::size_t k = 0; k < 3; ++k) {
        for (std::size_t l = 0; l < 3; ++l) out[a][b] += m[a][k] * inertia[k][l] * m[b][l];
      }
    }
  }
  return {out[0][0], out[1][1], out[2][2], out[0][1], out[0][2], out[1][2]};
}

std::optional<Vec3> turned(const urdf::Rotation& r, const std::optional<Vec3>& rpy) {
  if (unrotated(r)) return rpy;
  urdf::Rotation own;
  if (rpy) own.setFromRPY(rpy->x, rpy->y, rpy->z);
  Vec3 out;
  (r * own).getRPY(out.x, out.y, out.z);
  return out;
}

std::array<double, 6> shifted(const std::array<double, 6>& i, double m, const Vec3& d) {
  return {i[0] + m * (d.y * d.y + d.z * d.z), i[1] + m * (d.x * d.x + d.z * d.z), i[2] + m * (d.x * d.x + d.y * d.y),
          i[3] - m * d.x * d.y, i[4] - m * d.x * d.z, i[5] - m * d.y * d.z};
}

void merge_mass(PlanBody& body, const PlanMass& mass, const Vec3& centre) {
  const double total = body.mass.mass + mass.mass;
  const Vec3 joint = scaled(scaled(body.centre_of_mass, body.mass.mass) + scaled(centre, mass.mass), 1 / total);
  const std::array<double, 6> a = shifted(body.mass.inertia, body.mass.mass, body.centre_of_mass - joint);
  const std::array<double, 6> b = shifted(mass.inertia, mass.mass, centre - joint);
  for (std::size_t k = 0; k < a.size(); ++k) body.mass.inertia[k] = a[k] + b[k];
  body.mass.mass = total;
  body.centre_of_mass = joint;
}

}  // namespace bipedevo
