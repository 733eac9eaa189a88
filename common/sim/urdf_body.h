// Bodies as URDF files (liburdfdom): the paper's biped written out, and a body of pairs of the
// paper's legs read in, such as a robot's maker ships it. A <bipedevo> element (URDF readers ignore
// it) may say where the trunk starts, which links are the feet, and whose joint angles the file
// gives; what it does not say is found (docs/MODEL.md, "Bodies from URDF"):
//
//   <robot name="...">
//     <bipedevo joint_angles="urdf"><start xyz="0 0 3.6"/><foot side="left" link="left_foot"/>...</bipedevo>
//     <link>s and <joint>s
//   </robot>
//
// A body of more than one pair of legs names each foot's pair: <foot pair="front" side="left" ...>;
// the legs are read pair by pair (in the order the pairs first appear), left then right.
// Read as: the root link is the trunk (or the link a massless root frame is fixed to); each leg is,
// from the trunk to its foot link, two revolute joints (the hip: one ODE universal joint when the
// link between them has no mass or shape, else two hinges around that link), a link with mass (the
// upper leg), a revolute joint (the knee), a link with mass (the lower leg); links fixed to a body
// join it (their shapes, and their masses merged exactly). Joint and inertial origins may turn
// (rpy): the plan holds everything in the world's axes of the zero pose. Collision shapes are
// spheres, cylinders or boxes; each revolute joint's limit gives its stops, its start (0, or the
// limit nearest 0) and its effort the motor's torque; a continuous joint has no stops.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/sim/body_plan.h"
#include "common/sim/genome.h"

namespace bipedevo {

// The body as URDF text, every number with 17 significant digits so that reading it back gives
// the same plan, bit for bit.
[[nodiscard]] std::string to_urdf(const BodyPlan& body);

// What names a body: the digest (16 hex digits, common/util/digest.h) of its to_urdf text, so two
// files that differ only in layout or number format are one body.
[[nodiscard]] std::string body_digest(const BodyPlan& body);
// What a genome file records of the body it was evaluated on (none for the paper's biped).
[[nodiscard]] std::optional<BodyReference> body_reference(const BodyPlan* body);

// Reads a URDF document. `source` names it in errors. Throws std::invalid_argument naming the
// problem: liburdfdom's own message for a file that does not parse, or what is not supported (a
// joint type, a link without inertia where one is needed, no foot named or found, a pair without
// its left or right foot, a topology other than pairs of the paper's legs). Feet and the start
// not named in a <bipedevo> element are found: the leaf links with a collision shape, the start
// with the lowest shape on the ground.
// FEET, when given (--feet), are the feet's links, sided and paired as found feet are, whatever the
// file's <bipedevo> element names.
[[nodiscard]] BodyPlan body_from_urdf(const std::string& text, const std::string& source,
                                      const std::vector<std::string>& feet = {});
// What one of a file's units of length and of mass are in the simulator's (ul, um); its time is in
// seconds. SI (1, 1): a file in metres and kilograms is simulated in them as it is (gravity 9.8
// ul/s^2 is 9.8 m/s^2).
struct BodyUnits {
  double length = 1;
  double mass = 1;
  friend bool operator==(const BodyUnits&, const BodyUnits&) = default;
};
// --body-units: "si", or "LENGTH,MASS" (two positive numbers: ul per file length unit, um per file
// mass unit; "0.001,1" reads a file in millimetres). Throws std::invalid_argument naming the text.
[[nodiscard]] BodyUnits body_units_from_string(const std::string& text);
// The body in the simulator's units: lengths times units.length, masses times units.mass, inertias
// and torques times mass length^2; angles and joint speeds as they are. SI returns it unchanged.
[[nodiscard]] BodyPlan in_units(BodyPlan body, const BodyUnits& units);

// The same for a file, in UNITS.
[[nodiscard]] BodyPlan load_urdf_body(const std::string& path, const std::vector<std::string>& feet = {},
                                      const BodyUnits& units = {});

// The height of the body's lowest collision shape at the start (world z; the ground is at 0). A
// file that gives no <bipedevo><start> is placed with this at 0.
[[nodiscard]] double lowest_point(const BodyPlan& plan);

// The body a run's config.json records under "body" ({"name", "digest", "urdf"}), read and checked
// against its digest. Throws std::invalid_argument naming `source` and the problem.
[[nodiscard]] BodyPlan recorded_body(const nlohmann::json& record, const std::string& source);

}  // namespace bipedevo
