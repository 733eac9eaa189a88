// Bodies as URDF: the paper's biped written and read back is the same body, its world walks the
// same walk, and every file that is not a body of the paper's topology is refused by name.
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/sim/biped_world.h"
#include "common/sim/evaluation.h"
#include "common/sim/urdf_body.h"
#include "tests/common/sim/sim_test_support.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using namespace testing_support;

const Morphology kOddMorphology{.lower_leg_radius_ul = 0.13, .lower_leg_mass_um = 0.31, .upper_leg_radius_ul = 0.07,
                                .upper_leg_mass_um = 0.29, .waist_radius_ul = 0.11, .waist_mass_um = 0.5};

std::string paper_urdf(const Morphology& morphology = kMidMorphology) {
  return to_urdf(BipedModel::build(ModelConfig{}, morphology).body);
}

// `text` (the paper's biped's URDF) with `from` replaced by `to` (the first time it occurs).
std::string edited(const std::string& from, const std::string& to, std::string text = paper_urdf()) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string refusal(const std::string& text) {
  return error_of([&] { (void)body_from_urdf(text, "robot.urdf"); });
}

TEST(UrdfBody, ThePaperBipedReadsBackAsTheSameBodyNumberForNumber) {
  for (const Morphology& m : {kMidMorphology, kOddMorphology}) {
    const BodyPlan built = BipedModel::build(ModelConfig{}, m).body;
    const BodyPlan read = body_from_urdf(to_urdf(built), "paper.urdf");
    EXPECT_TRUE(read == built);
    EXPECT_EQ(to_urdf(read), to_urdf(built));
  }
}

TEST(UrdfBody, ItsWorldWalksTheSameWalkAsTheBuiltInOne) {
  const BipedModel built = BipedModel::build(ModelConfig{}, kOddMorphology);
  const BipedModel read = BipedModel::from_plan(ModelConfig{}, body_from_urdf(to_urdf(built.body), "paper.urdf"));
  EXPECT_EQ(read.knee_height_ul, built.knee_height_ul);
  EXPECT_EQ(read.waist_height_ul, built.waist_height_ul);
  EXPECT_EQ(read.limb_length_ul, built.limb_length_ul);
  EXPECT_EQ(read.waist_width_ul, built.waist_width_ul);
  FixedCommands bend;
  bend.targets[0][static_cast<int>(LegJoint::kHipPitch)] = 0.4;
  bend.targets[1][static_cast<int>(LegJoint::kKnee)] = -0.6;
  Recorder a, b;
  simulate(built, bend, 400, &a);
  simulate(read, bend, 400, &b);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < 3; ++j) ASSERT_EQ(a.rows[i].state.angle_rad[side][j], b.rows[i].state.angle_rad[side][j]) << i;
    }
    ASSERT_EQ(a.rows[i].state.waist.x, b.rows[i].state.waist.x) << i;
    ASSERT_EQ(a.rows[i].state.contact, b.rows[i].state.contact) << i;
  }
}

TEST(UrdfBody, ABoxShapedFootIsABodyToo) {
  // A box instead of the foot's cylinder: read, simulated, drawn as a box.
  const std::string text = edited("<geometry><cylinder radius=\"0.40000000000000002\" length=\"0.80000000000000004\"/>",
                                  "<geometry><box size=\"0.4 0.8 1.0\"/>");
  const BipedModel model = BipedModel::from_plan(ModelConfig{}, body_from_urdf(text, "box-feet.urdf"));
  BipedWorld world(model);
  int boxes = 0;
  for (const GeomShape& s : world.shapes()) boxes += s.kind == GeomShape::Kind::kBox ? 1 : 0;
  EXPECT_EQ(boxes, 1);
  FixedCommands stand;
  Recorder trace;
  simulate(model, stand, 200, &trace);
  EXPECT_GT(trace.rows.back().state.waist.z, model.knee_height_ul);
}

TEST(UrdfBody, TravelsInTheSettingsTextAndOnlyWhenGiven) {
  const ModelConfig model;
  const BodyPlan body = body_from_urdf(edited("<robot name=\"paper-biped\">", "<robot name=\"other\">"), "other.urdf");
  EXPECT_EQ(settings_json(model, nullptr), nlohmann::json(model).dump());  // the paper's biped: as before bodies
  const SentSettings sent = parse_settings_json(settings_json(model, &body));
  ASSERT_TRUE(sent.body);
  EXPECT_TRUE(*sent.body == body);
  EXPECT_TRUE(sent.model == model);
  EXPECT_FALSE(parse_settings_json(settings_json(model, nullptr)).body);
  EXPECT_EQ(body_digest(body), body_digest(*sent.body));
  EXPECT_NE(body_digest(body), body_digest(BipedModel::build(ModelConfig{}, kMidMorphology).body));
  EXPECT_EQ(error_of([] { (void)parse_settings_json("{\"body_urdf\": 3}"); }),
            "\"body_urdf\" must be a URDF document as a string");
  EXPECT_EQ(error_of([] { (void)parse_settings_json("{\"body_urdf\": \"<robot\"}"); }).rfind("the sent body: not XML", 0), 0u);
}

// A link fixed to the waist with a mass: one rigid body, its mass, centre and inertia the sums by
// the parallel axes (worked out here by hand for a tail of 2 um whose centre is 0.5 ul ahead of
// and 1 ul above the waist's frame, its inertia about its centre diag(0.1, 0.2, 0.3)).
TEST(UrdfBody, AFixedLinksMassIsMergedIntoItsParentExactly) {
  const BodyPlan plain = body_from_urdf(paper_urdf(), "robot.urdf");
  const BodyPlan merged = body_from_urdf(
      edited("</robot>", "  <joint name=\"tail_mount\" type=\"fixed\"><parent link=\"waist\"/><child link=\"tail\"/>"
                         "<origin xyz=\"0.5 0 0.25\"/></joint>\n  <link name=\"tail\"><inertial><origin xyz=\"0 0 0.75\"/>"
                         "<mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.2\" izz=\"0.3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
                         "</inertial></link>\n</robot>"),
      "robot.urdf");
  const PlanBody& waist = plain.bodies[0];
  ASSERT_EQ(waist.centre_of_mass, (Vec3{0, 0, 0}));  // the paper's waist: its centre at its frame
  const double mw = waist.mass.mass, m = mw + 2;
  const Vec3 c{2 * 0.5 / m, 0, 2 * 1.0 / m};  // the joint centre: the tail's 2 um at (0.5, 0, 1)
  const Vec3 dw{-c.x, 0, -c.z}, dt{0.5 - c.x, 0, 1 - c.z};
  const auto& iw = waist.mass.inertia;
  const PlanBody& body = merged.bodies[0];
  EXPECT_DOUBLE_EQ(body.mass.mass, m);
  EXPECT_DOUBLE_EQ(body.centre_of_mass.x, c.x);
  EXPECT_DOUBLE_EQ(body.centre_of_mass.y, 0);
  EXPECT_DOUBLE_EQ(body.centre_of_mass.z, c.z);
  EXPECT_DOUBLE_EQ(body.mass.inertia[0], iw[0] + mw * dw.z * dw.z + 0.1 + 2 * dt.z * dt.z);  // Ixx: y^2 + z^2
  EXPECT_DOUBLE_EQ(body.mass.inertia[1], iw[1] + mw * (dw.x * dw.x + dw.z * dw.z) + 0.2 + 2 * (dt.x * dt.x + dt.z * dt.z));
  EXPECT_DOUBLE_EQ(body.mass.inertia[2], iw[2] + mw * dw.x * dw.x + 0.3 + 2 * dt.x * dt.x);  // Izz: x^2 + y^2
  EXPECT_DOUBLE_EQ(body.mass.inertia[3], 0);                                                // Ixy: no y offset
  EXPECT_DOUBLE_EQ(body.mass.inertia[4], -mw * dw.x * dw.z - 2 * dt.x * dt.z);              // Ixz
  EXPECT_DOUBLE_EQ(body.mass.inertia[5], 0);
  // The rest of the body is untouched, and the merged body writes and reads back as itself.
  EXPECT_EQ(merged.bodies[1].mass, plain.bodies[1].mass);
  EXPECT_EQ(body_digest(body_from_urdf(to_urdf(merged), "again.urdf")), body_digest(merged));
}

// A ROS robot's root: a massless frame with no shape (base_link) fixed to the trunk. The trunk is
// the link it holds, placed by the fixed joint: the same body as without that frame.
TEST(UrdfBody, AMasslessRootFrameFixedToTheTrunkIsTheTrunksFrame) {
  std::string text = edited("<start xyz=\"0 0 3.6000000000000001\"/>", "<start xyz=\"0 0 3.1000000000000001\"/>");
  text = edited("<link name=\"waist\">", "<link name=\"base_link\"/>\n  <joint name=\"base_to_waist\" type=\"fixed\">"
                "<parent link=\"base_link\"/><child link=\"waist\"/><origin xyz=\"0 0 0.5\"/></joint>\n  <link name=\"waist\">", text);
  const BodyPlan body = body_from_urdf(text, "robot.urdf");
  const BodyPlan plain = body_from_urdf(paper_urdf(), "robot.urdf");
  EXPECT_EQ(body.bodies[0].name, "waist");
  EXPECT_DOUBLE_EQ(body.bodies[0].frame.z, 3.1000000000000001 + 0.5);
  EXPECT_EQ(body_digest(body), body_digest(plain));
  // A root with a mass, or with a shape, is the trunk itself, as before.
  EXPECT_NE(refusal(edited("<link name=\"base_link\"/>", "<link name=\"base_link\"><collision><geometry><sphere radius=\"0.1\"/>"
                           "</geometry></collision></link>", text)).find("is not on a limb that moves from the trunk 'base_link'"),
            std::string::npos);
}

// A real robot's hip: the link between the abduction and the pitch joint has a mass (here 0.02 um,
// the paper's joint origins kept), so it is a body and the hip two hinges. The motors drive both
// (the pitch swings 0.16 rad in the first 100 steps), and the walk stays within 1e-4 rad of the
// paper's universal hip, which the same file without that mass gives (measured 5.4e-5).
TEST(UrdfBody, AHipLinkWithAMassMakesTheHipTwoHingesAroundABody) {
  const std::string mass = "<inertial><mass value=\"0.02\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" "
                           "ixz=\"0\" iyz=\"0\"/></inertial>";
  std::string text = edited("<link name=\"left_hip\"/>", "<link name=\"left_hip\">" + mass + "</link>");
  text = edited("<link name=\"right_hip\"/>", "<link name=\"right_hip\">" + mass + "</link>", text);
  const auto body = std::make_shared<const BodyPlan>(body_from_urdf(text, "robot.urdf"));
  ASSERT_EQ(body->bodies.size(), 7u);  // the waist, and per leg its hip link, upper and lower leg
  for (int leg = 0; leg < 2; ++leg) {
    const PlanLeg& l = body->legs[static_cast<std::size_t>(leg)];
    ASSERT_GE(l.hip_link, 1);
    EXPECT_EQ(body->body(l.hip_link).mass.mass, 0.02);
    EXPECT_EQ(body->hip(leg).kind, PlanJoint::Kind::kHinge);
    EXPECT_EQ(body->hip(leg).child, l.hip_link);
    EXPECT_EQ(body->joints[static_cast<std::size_t>(l.hip_pitch)].parent, l.hip_link);
    EXPECT_EQ(body->hip_pitch_range(leg), body_from_urdf(paper_urdf(), "robot.urdf").hip_pitch_range(leg));
  }
  EXPECT_TRUE(body_from_urdf(to_urdf(*body), "again.urdf") == *body);  // written and read back

  auto walk = [](std::shared_ptr<const BodyPlan> plan) {
    Recorder rows;
    const EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 300, .model = {}, .body = plan};
    (void)evaluate_genome(test_genome(), settings, &rows);
    return rows.rows;
  };
  const auto split = walk(body);
  const auto paper = walk(std::make_shared<const BodyPlan>(body_from_urdf(paper_urdf(), "robot.urdf")));
  ASSERT_GE(split.size(), 100u);
  double lowest = 1e9, highest = -1e9, apart = 0;
  for (std::size_t k = 0; k < 100; ++k) {
    for (int j = 0; j < 2; ++j) {  // hip roll, hip pitch
      const double a = split[k].state.angle_rad[0][static_cast<std::size_t>(j)];
      apart = std::max(apart, std::abs(a - paper[k].state.angle_rad[0][static_cast<std::size_t>(j)]));
      if (j == 1) {
        lowest = std::min(lowest, a);
        highest = std::max(highest, a);
      }
    }
  }
  EXPECT_GT(highest - lowest, 0.1) << "the hip pitch hinge does not move";
  EXPECT_LT(apart, 1e-4) << "two hinges around a light link walk away from the universal hip";
}

// A file as a robot's maker ships it has no <bipedevo> element: the feet are its leaf links with a
// collision shape, sided by where they start (+y left) and paired front to back, and it starts
// with its lowest shape on the ground. The committed bodies without theirs read as the same legs,
// every body raised or lowered alike.
TEST(UrdfBody, WithoutABipedevoElementTheFeetAreFoundFromTheTreeAndTheStartFromTheFeet) {
  auto without_element = [](std::string text) {
    const std::size_t from = text.find("  <bipedevo>"), to = text.find("</bipedevo>\n");
    EXPECT_NE(from, std::string::npos);
    return text.erase(from, to + 12 - from);
  };
  std::vector<std::pair<std::string, std::string>> files = {{"paper", paper_urdf()}};
  for (const char* name : {"quadruped.urdf", "quadruped-headed.urdf", "hexapod.urdf"}) {
    files.emplace_back(name, read_file(std::string(BIPEDEVO_BODIES_DIR) + "/" + name));
  }
  for (const auto& [name, text] : files) {
    const BodyPlan named = body_from_urdf(text, name);
    const BodyPlan found = body_from_urdf(without_element(text), name);
    EXPECT_EQ(found.legs, named.legs) << name;
    ASSERT_EQ(found.bodies.size(), named.bodies.size()) << name;
    EXPECT_NEAR(lowest_point(found), 0, 1e-12) << name;
    const double raised = found.bodies[0].frame.z - named.bodies[0].frame.z;
    for (std::size_t k = 0; k < found.bodies.size(); ++k) {
      EXPECT_NEAR(found.bodies[k].frame.z - named.bodies[k].frame.z, raised, 1e-12) << name << " body " << k;
      EXPECT_EQ(found.bodies[k].frame.x, named.bodies[k].frame.x) << name;
    }
    // The committed files start their lowest shapes on the ground (measured: 4.4e-16 ul off it).
    EXPECT_NEAR(raised, 0, 1e-12) << name << " starts " << raised << " ul off the ground";
  }
  // Feet it cannot side or pair are refused, naming what to do.
  std::string midline = without_element(paper_urdf());
  EXPECT_NE(refusal(edited("<origin xyz=\"0 0.80000000000000004 0\"/>\n    <axis", "<origin xyz=\"0 0 0\"/>\n    <axis", midline))
                .find("starts on the trunk's midline: name the feet in a <bipedevo> element"), std::string::npos);
}

// A file's joint angles are URDF's (a joint at +q has turned its child by q right-handed about its
// axis), where ODE reads such a turn as -q: the plan keeps ODE's, the file's axes negated. The
// paper's biped written with its axes negated and joint_angles="urdf" is the same plan.
TEST(UrdfBody, AURDFFilesAnglesAreURDFsTheSameBodyAsODEsWithItsAxesNegated) {
  const std::string ode = paper_urdf();
  std::string urdf = edited("<bipedevo>", "<bipedevo joint_angles=\"urdf\">", ode);
  int axes = 0;
  for (std::size_t at = urdf.find("<axis xyz=\""); at != std::string::npos; at = urdf.find("<axis xyz=\"", at + 1)) {
    const std::size_t from = at + 11, to = urdf.find('"', from);
    std::istringstream in(urdf.substr(from, to - from));
    std::string negated;
    for (double v = 0; in >> v;) negated += (negated.empty() ? "" : " ") + fmt::format("{:.17g}", -v + 0.0);
    urdf.replace(from, to - from, negated);
    ++axes;
  }
  EXPECT_EQ(axes, 6);
  BodyPlan read = body_from_urdf(urdf, "robot.urdf");
  EXPECT_TRUE(read.urdf_joint_angles);
  EXPECT_EQ(to_urdf(read), urdf) << "written back, the file is not the same text";
  read.urdf_joint_angles = false;
  EXPECT_TRUE(read == body_from_urdf(ode, "robot.urdf"));
  EXPECT_NE(refusal(edited("<bipedevo>", "<bipedevo joint_angles=\"degrees\">", ode))
                .find("<bipedevo joint_angles> must be \"urdf\" or \"ode\", not \"degrees\""),
            std::string::npos);
}

// The Unitree A1 as its maker ships it (docs/bodies/unitree-a1): its feet are the four leaf links at
// the legs' ends (not the IMU's box on the trunk nor the shoulders' covers on the hip links), each
// leg three hinges, and each joint starts at 0 or at the limit nearest 0: the knees (-2.70 to
// -0.92 rad) at -0.92. A knee turned by -0.92 rad about +y (URDF's sense) puts the foot, 0.2 m
// below it in the zero pose, 0.2 sin(0.92) ahead of it; the hip pitch at 0 keeps the knee below the
// hip; and the feet are on the ground.
TEST(UrdfBody, TheUnitreeA1ReadsAsItsMakerShipsItAndStartsWithinItsLimits) {
  const BodyPlan a1 = load_urdf_body(std::string(BIPEDEVO_BODIES_DIR) + "/unitree-a1/a1.urdf");
  ASSERT_EQ(a1.leg_count(), 4);
  std::vector<std::string> feet;
  for (const PlanLeg& leg : a1.legs) feet.push_back(a1.body(leg.lower).shapes[static_cast<std::size_t>(leg.foot_shape)].link);
  EXPECT_EQ(feet, (std::vector<std::string>{"FL_foot", "FR_foot", "RL_foot", "RR_foot"}));
  EXPECT_EQ(a1.legs[0].name(), "front_left");
  EXPECT_GE(a1.legs[0].hip_link, 0) << "the abduction link has mass: two hinges";
  EXPECT_EQ(a1.torque_max, 33.5);
  // Named on the command line (--feet), in any order: the same legs; a link that is not there, or
  // feet that do not pair, refused by name.
  const std::string text = read_file(std::string(BIPEDEVO_BODIES_DIR) + "/unitree-a1/a1.urdf");
  EXPECT_TRUE(body_from_urdf(text, "a1.urdf", {"RR_foot", "FL_foot", "RL_foot", "FR_foot"}) == a1);
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(text, "a1.urdf", {"FL_foot", "FR_foot", "RL_foot", "RR_toe"}); }),
            "a1.urdf: foot 'RR_toe' is not a link of the file");
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(text, "a1.urdf", {"FL_foot", "FR_foot", "RL_foot"}); }),
            "a1.urdf: no feet named in a <bipedevo> element, and --feet names 3 (2, 4 or 6 feet are paired; name "
            "them with --feet)");
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(text, "a1.urdf", {"FL_foot", "RL_foot"}); }),
            "a1.urdf: the feet do not pair left and right from front to back ('RL_foot'): name them in a <bipedevo> element");
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(text, "a1.urdf", {"FL_foot", "FR_foot", "FL_calf", "FR_calf"}); }),
            "a1.urdf: joint 'FL_hip_joint' is on two feet's legs (each foot needs a limb of its own from the trunk)");
  const double knee = -0.916297857297;
  EXPECT_EQ(a1.knee(0).start1, knee);
  EXPECT_EQ(a1.hip(0).start1, 0);
  const BipedModel model = BipedModel::from_plan(ModelConfig{}, a1);
  const BipedWorld world(model);
  const BipedState state = world.state();
  for (int leg = 0; leg < 4; ++leg) {
    const auto& angle = state.angle_rad[static_cast<std::size_t>(leg)];
    EXPECT_NEAR(angle[static_cast<int>(LegJoint::kKnee)], knee, 1e-12) << leg;
    EXPECT_NEAR(angle[static_cast<int>(LegJoint::kHipPitch)], 0, 1e-12) << leg;
    EXPECT_NEAR(angle[static_cast<int>(LegJoint::kHipRoll)], 0, 1e-12) << leg;
    const double hip_x = leg < 2 ? 0.1805 : -0.1805;
    EXPECT_NEAR(state.foot[static_cast<std::size_t>(leg)].x - hip_x, 0.2 * std::sin(-knee), 1e-9) << leg;
    EXPECT_NEAR(state.foot_clearance[static_cast<std::size_t>(leg)], 0, 1e-9) << leg;
  }
}

// The Unitree H1 as its maker ships it (docs/bodies/unitree-h1): legs of five joints (hip yaw,
// roll, pitch, knee, ankle), each a chain of hinges with every link a body; its torso and arms on
// no leg, held at 0, so their links join the pelvis with their masses (30.974 kg in all, the file's
// pelvis, torso and eight arm links); the feet found as the two limb ends that reach the ground (the
// elbows are limb ends too). Written out and read back it is the same body, and its networks read
// and drive five joints a leg.
TEST(UrdfBody, TheUnitreeH1ReadsAsLegsOfFiveHingesWithItsArmsHeld) {
  const BodyPlan h1 = load_urdf_body(std::string(BIPEDEVO_BODIES_DIR) + "/unitree-h1/h1.urdf");
  ASSERT_EQ(h1.leg_count(), 2);
  EXPECT_EQ(h1.leg_joints(), 5);
  EXPECT_EQ(h1.bodies.size(), 11u);
  EXPECT_EQ(h1.bodies[0].name, "pelvis");
  EXPECT_NEAR(h1.bodies[0].mass.mass, 30.974, 1e-12);
  EXPECT_EQ(h1.axis_labels(0), (std::vector<std::string>{"left_hip_yaw_joint", "left_hip_roll_joint", "left_hip_pitch_joint",
                                                         "left_knee_joint", "left_ankle_joint"}));
  EXPECT_EQ(h1.knee(1).name, "right_knee_joint") << "the joint nearest halfway down the leg";
  std::vector<std::string> feet;
  for (const PlanLeg& leg : h1.legs) feet.push_back(h1.body(leg.lower).shapes[static_cast<std::size_t>(leg.foot_shape)].link);
  EXPECT_EQ(feet, (std::vector<std::string>{"left_ankle_link", "right_ankle_link"}));
  const BodyPlan written = body_from_urdf(to_urdf(h1), "h1-written.urdf");
  EXPECT_EQ(to_urdf(written), to_urdf(h1));
  EXPECT_TRUE(written.legs == h1.legs);
  EXPECT_TRUE(written.joints == h1.joints);
  EXPECT_TRUE(written.bodies == h1.bodies);
  EXPECT_TRUE(written == h1);
  const BipedModel model = BipedModel::from_plan(ModelConfig{}, h1);
  EXPECT_EQ(model.leg_joints, 5);
  EXPECT_EQ(model.range(3).max_rad, 2.05) << "the knee's limits";
  const BipedWorld world(model);
  const BipedState state = world.state();
  for (int leg = 0; leg < 2; ++leg) {
    for (int a = 0; a < 5; ++a) EXPECT_NEAR(state.angle_rad[static_cast<std::size_t>(leg)][static_cast<std::size_t>(a)], 0, 1e-12);
    EXPECT_NEAR(state.foot_clearance[static_cast<std::size_t>(leg)], 0, 1e-9) << leg;
  }
  // Genomes laid out from the body: n = 5 + 1 inputs, 5 outputs, 5 initial commands a leg.
  EXPECT_EQ(layout_for(Controller::kDecoupled, 1, 5).genes(), 69 + 3 + 10);
  EXPECT_EQ(layout_for(Controller::kContralateral, 1, 5).genes(), 69 + 16 + 3 + 10);
  EXPECT_EQ(layout_for(Controller::kGlobal, 1, 5).genes(), 4 * 10 + 16 + 25 + 3 + 10);
  EXPECT_EQ(error_of([] { (void)layout_for(Controller::kMonolithic, 1, 5); }),
            "the monolithic controller drives the paper's biped only (one pair of legs), not legs of 5 joints");
  EXPECT_EQ(error_of([] { (void)layout_for(controller_from_string("matsuoka"), 1, 5); }),
            "the matsuoka controller drives legs of three joints, not 5");
  EXPECT_EQ(error_of([] { (void)layout_for(Controller::kDecoupled, 1, 7); }), "a leg has 1 to 6 joint axes, not 7");
  // Each leg's five targets follow its network: a step of commands moves every joint axis.
  std::vector<double> genes(static_cast<std::size_t>(layout_for(Controller::kDecoupled, 1, 5).genes()), 0.5);
  NetworkController controller(model, genes, Controller::kDecoupled);
  MotorOutputs outputs{};
  const JointTargets targets = controller.commands(model.config.initial_command_steps, state, outputs);
  for (int a = 0; a < 5; ++a) {
    EXPECT_NE(outputs[0][static_cast<std::size_t>(a)], 0) << a;
    EXPECT_EQ(targets[0][static_cast<std::size_t>(a)], model.command_range(a).from_unit(outputs[0][static_cast<std::size_t>(a)]));
  }
  EXPECT_EQ(outputs[0][5], 0) << "no sixth axis";
  // The hands named as feet: held 1.23 m above the soles, they do not reach the ground.
  EXPECT_EQ(error_of([] { (void)load_urdf_body(std::string(BIPEDEVO_BODIES_DIR) + "/unitree-h1/h1.urdf", {"left_elbow_link", "right_elbow_link"}); }),
            std::string(BIPEDEVO_BODIES_DIR) + "/unitree-h1/h1.urdf: foot 'left_elbow_link' does not reach the ground: its shapes end "
            "1.23 above the body's lowest, more than a tenth of its height");
}

// --body-units: a file's lengths and masses in the simulator's units. SI is the file as it is; the
// paper's biped read in LENGTH 2, MASS 8 has every length doubled, every mass times 8, inertias and
// torques times 8 x 4, its joints' limits and speeds unchanged, a valid plan; bad texts are named.
TEST(UrdfBody, BodyUnitsScaleLengthsMassesInertiasAndTorques) {
  const std::string path = testing::TempDir() + "/units-biped.urdf";
  {
    std::ofstream out(path);
    out << paper_urdf();
  }
  const BodyPlan si = load_urdf_body(path);
  EXPECT_TRUE(load_urdf_body(path, {}, body_units_from_string("si")) == si);
  EXPECT_TRUE(in_units(si, {}) == si);
  const BodyPlan big = load_urdf_body(path, {}, body_units_from_string("2,8"));
  ASSERT_EQ(big.bodies.size(), si.bodies.size());
  for (std::size_t b = 0; b < si.bodies.size(); ++b) {
    EXPECT_DOUBLE_EQ(big.bodies[b].frame.z, 2 * si.bodies[b].frame.z);
    EXPECT_DOUBLE_EQ(big.bodies[b].centre_of_mass.z, 2 * si.bodies[b].centre_of_mass.z);
    EXPECT_EQ(big.bodies[b].mass.mass, 8 * si.bodies[b].mass.mass);
    EXPECT_EQ(big.bodies[b].mass.inertia[0], 32 * si.bodies[b].mass.inertia[0]);
    EXPECT_EQ(big.bodies[b].shapes[0].radius, 2 * si.bodies[b].shapes[0].radius);
  }
  EXPECT_EQ(big.torque_max, 32 * si.torque_max);
  EXPECT_TRUE(big.knee(0).range1 == si.knee(0).range1);
  EXPECT_EQ(big.joints[0].origin.y, 2 * si.joints[0].origin.y);
  EXPECT_NO_THROW(big.validate());
  EXPECT_DOUBLE_EQ(lowest_point(big), 2 * lowest_point(si));
  for (const std::string bad : {"mm", "2", "2,0", "-1,1", "1,2x", "nan,1"}) {
    EXPECT_EQ(error_of([&] { (void)body_units_from_string(bad); }),
              "--body-units must be \"si\" or LENGTH,MASS (two positive numbers: ul per unit of the file's lengths, um per "
              "unit of its masses), not \"" + bad + "\"") << bad;
  }
}

// Near: two plans of one body written in different frames (their numbers within 1e-12).
void expect_near(const BodyPlan& a, const BodyPlan& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  auto near = [](const Vec3& u, const Vec3& v, const std::string& what) {
    EXPECT_NEAR(u.x, v.x, 1e-12) << what;
    EXPECT_NEAR(u.y, v.y, 1e-12) << what;
    EXPECT_NEAR(u.z, v.z, 1e-12) << what;
  };
  for (std::size_t k = 0; k < a.bodies.size(); ++k) {
    const PlanBody &x = a.bodies[k], &y = b.bodies[k];
    near(x.frame, y.frame, x.name + " frame");
    near(x.centre_of_mass, y.centre_of_mass, x.name + " centre");
    EXPECT_EQ(x.mass.mass, y.mass.mass) << x.name;
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(x.mass.inertia[i], y.mass.inertia[i], 1e-12) << x.name << " inertia " << i;
    ASSERT_EQ(x.shapes.size(), y.shapes.size()) << x.name;
    for (std::size_t i = 0; i < x.shapes.size(); ++i) near(x.offset(x.shapes[i]), y.offset(y.shapes[i]), x.name + " shape");
  }
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t k = 0; k < a.joints.size(); ++k) {
    near(a.joints[k].origin, b.joints[k].origin, a.joints[k].name + " origin");
    near(a.joints[k].axis1, b.joints[k].axis1, a.joints[k].name + " axis 1");
    near(a.joints[k].axis2, b.joints[k].axis2, a.joints[k].name + " axis 2");
  }
}

// A joint origin or an inertial origin with an rpy turns what it places: the plan is the same body
// as the file written without the turn. The left knee's frame turned half a turn about z (its axis
// written in the turned frame, +y for -y; the lower leg's shapes and foot lie on the turned z, so
// they stay), and the waist's inertia written about axes turned a quarter about z (ixx and iyy
// swapped): the same bodies, joints and shapes within 1e-12, and the same walk within 1e-9 rad.
TEST(UrdfBody, RotatedJointAndInertialOriginsTurnWhatTheyPlace) {
  const std::string plain = paper_urdf(kOddMorphology);
  std::string turned = edited("<origin xyz=\"0 0 -1.6000000000000001\"/>\n    <axis xyz=\"0 -1 0\"/>",
                              "<origin xyz=\"0 0 -1.6000000000000001\" rpy=\"0 0 3.141592653589793\"/>\n    <axis xyz=\"0 1 0\"/>",
                              plain);
  const BodyPlan a = body_from_urdf(plain, "plain.urdf");
  const PlanBody waist = a.bodies[0];
  const std::string inertia = fmt::format("ixx=\"{:.17g}\" iyy=\"{:.17g}\"", waist.mass.inertia[0], waist.mass.inertia[1]);
  ASSERT_NE(turned.find(inertia), std::string::npos);
  turned = edited(inertia, fmt::format("ixx=\"{:.17g}\" iyy=\"{:.17g}\"", waist.mass.inertia[1], waist.mass.inertia[0]), turned);
  const std::string centre = "<origin xyz=\"" + fmt::format("{:.17g} {:.17g} {:.17g}", waist.centre_of_mass.x,
                                                             waist.centre_of_mass.y, waist.centre_of_mass.z) + "\"";
  turned = edited(centre + "/>\n      <mass", centre + " rpy=\"0 0 1.5707963267948966\"/>\n      <mass", turned);
  const BodyPlan b = body_from_urdf(turned, "turned.urdf");
  EXPECT_NE(to_urdf(b), plain) << "nothing was turned";
  expect_near(a, b);
  EXPECT_TRUE(body_from_urdf(to_urdf(b), "again.urdf") == b) << "written back in the world's axes, not the same plan";
  FixedCommands bend;
  bend.targets[0][static_cast<int>(LegJoint::kKnee)] = -0.6;
  bend.targets[1][static_cast<int>(LegJoint::kHipPitch)] = 0.3;
  Recorder x, y;
  simulate(BipedModel::from_plan(ModelConfig{}, a), bend, 300, &x);
  simulate(BipedModel::from_plan(ModelConfig{}, b), bend, 300, &y);
  ASSERT_EQ(x.rows.size(), y.rows.size());
  for (std::size_t k = 0; k < x.rows.size(); ++k) {
    for (int leg = 0; leg < 2; ++leg) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(x.rows[k].state.angle_rad[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)],
                    y.rows[k].state.angle_rad[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)], 1e-9);
      }
    }
  }
  EXPECT_LT(x.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)], -0.3) << "the knee did not bend";
}

// A continuous joint has no stops; the networks map onto -pi..pi. The paper's knees made continuous
// (a target of +0.5 rad, past the straight knee where the revolute knee stops at 0) reach it, and the
// file written back says continuous.
TEST(UrdfBody, AContinuousJointTurnsPastWhereALimitWouldStopIt) {
  std::string text = paper_urdf();
  for (const char* knee : {"left_knee", "right_knee"}) {
    const std::string from = std::string("name=\"") + knee + "\" type=\"revolute\"";
    text = edited(from, std::string("name=\"") + knee + "\" type=\"continuous\"", text);
  }
  const BodyPlan free = body_from_urdf(text, "robot.urdf");
  EXPECT_TRUE(free.knee(0).continuous1);
  EXPECT_EQ(free.knee(1).range1.max_rad, std::numbers::pi);
  EXPECT_EQ(free.knee(0).range1.min_rad, -std::numbers::pi);
  EXPECT_NE(to_urdf(free).find("name=\"left_knee\" type=\"continuous\""), std::string::npos);
  EXPECT_TRUE(body_from_urdf(to_urdf(free), "again.urdf") == free);
  const auto knee_after = [](const BodyPlan& body) {
    FixedCommands straight;
    for (auto& leg : straight.targets) leg[static_cast<int>(LegJoint::kKnee)] = 0.5;
    Recorder trace;
    simulate(BipedModel::from_plan(ModelConfig{}, body), straight, 300, &trace);
    return trace.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)];
  };
  EXPECT_GT(knee_after(free), 0.3);
  EXPECT_LT(knee_after(body_from_urdf(paper_urdf(), "robot.urdf")), 0.05);
}

// A real robot's motors differ (its abduction, hip and knee): each joint its own effort. Knees of
// effort 5 let a bent knee sink on a standing biped whose hips keep 150; at 150 everywhere it holds
// (as Biped.StandsAndHoldsABentKneeAtTheScreensLevels finds for the built-in biped at 5 and 20).
TEST(UrdfBody, EachJointHasItsOwnEffortWhenTheyDiffer) {
  std::string text = paper_urdf();
  for (const char* knee : {"left_knee", "right_knee"}) {
    const std::size_t at = text.find("effort=\"150\"", text.find(std::string("<joint name=\"") + knee + "\""));
    text.replace(at, 13, "effort=\"5\"");
  }
  const BodyPlan weak = body_from_urdf(text, "robot.urdf");
  EXPECT_EQ(weak.torque_max, 150);
  EXPECT_EQ(weak.knee(0).torque(1, weak.torque_max), 5);
  EXPECT_EQ(weak.hip(0).torque(1, weak.torque_max), 150);
  EXPECT_EQ(weak.hip(1).torque(2, weak.torque_max), 150);
  EXPECT_TRUE(body_from_urdf(to_urdf(weak), "again.urdf") == weak);
  const BodyPlan plain = body_from_urdf(paper_urdf(), "robot.urdf");
  EXPECT_EQ(plain.knee(0).torque1, 0);  // one effort everywhere: the plan as before
  const auto knee_after_a_bend = [](const BodyPlan& body) {
    FixedCommands bent;
    for (auto& leg : bent.targets) leg[static_cast<int>(LegJoint::kKnee)] = -0.3;
    Recorder trace;
    simulate(BipedModel::from_plan(ModelConfig{}, body), bent, 400, &trace);
    return trace.rows.back().state.angle_rad[0][static_cast<int>(LegJoint::kKnee)];
  };
  EXPECT_NEAR(knee_after_a_bend(plain), -0.3, 0.01);
  EXPECT_LT(knee_after_a_bend(weak), -0.6);
}

TEST(UrdfBody, RefusesWhatIsNotABodyOfThePaperTopologyNamingTheProblem) {
  EXPECT_EQ(refusal("<robot name=\"x\">\n  <link name=\"a\" =/>\n</robot>"), "robot.urdf: not XML: Error reading Attributes. (line 2, column 18)");
  EXPECT_NE(refusal("<robot name=\"x\"><joint name=\"j\" type=\"revolute\"/></robot>").find("robot.urdf: not a URDF robot: "),
            std::string::npos);
  EXPECT_EQ(refusal(edited("    <foot side=\"right\" link=\"right_foot\"/>\n", "")),
            "robot.urdf: <bipedevo> must name a left and a right foot (<foot side=... link=.../>)");
  EXPECT_EQ(refusal(edited("link=\"left_foot\"/>", "link=\"toe\"/>")),
            "robot.urdf: the left foot names a link that is not there: 'toe'");
  EXPECT_EQ(refusal(edited("name=\"left_knee\" type=\"revolute\"", "name=\"left_knee\" type=\"prismatic\"")),
            "robot.urdf: joint 'left_knee': its type is not supported (revolute, continuous and fixed joints are)");
  const std::string upper = "<link name=\"left_upper_leg\">\n    <inertial>";
  const std::string text = paper_urdf();
  const std::size_t from = text.find(upper) + upper.size() - 10;
  const std::size_t to = text.find("</inertial>", from) + 11;
  EXPECT_EQ(refusal(std::string(text).replace(from, to - from, "")),
            "robot.urdf: link 'left_upper_leg' needs an <inertial> with a mass (its own, or of a link fixed to it)");
  EXPECT_EQ(refusal(edited("<geometry><sphere radius=\"0.20000000000000001\"/>", "<geometry><mesh filename=\"a.stl\"/>")),
            "robot.urdf: link 'waist': a mesh collision is not supported (sphere, cylinder, box are)");
  EXPECT_EQ(refusal(edited("<geometry><sphere radius=\"0.20000000000000001\"/>", "<geometry><capsule radius=\"0.2\" length=\"1\"/>")),
            "robot.urdf: link 'waist': 2 of its collisions could not be read: a geometry URDF does not have (liburdfdom reads "
            "sphere, cylinder, box and mesh; a capsule is a cylinder with two spheres)");
  // A joint on no leg (an arm's) is held at 0, its link joining the trunk; where 0 is outside its
  // limits it cannot be, and is refused by name.
  const std::string arm = "  <joint name=\"arm\" type=\"revolute\"><parent link=\"waist\"/><child link=\"arm\"/>"
                          "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"0\"/></joint>\n  <link name=\"arm\"/>\n</robot>";
  EXPECT_TRUE(body_from_urdf(edited("</robot>", arm), "robot.urdf") == body_from_urdf(paper_urdf(), "robot.urdf"));
  EXPECT_EQ(refusal(edited("</robot>", std::string(arm).replace(arm.find("lower=\"0\""), 9, "lower=\"0.5\""))),
            "robot.urdf: joint 'arm' is on no leg: it is held at 0, which is outside its limits");
  EXPECT_EQ(refusal(edited("</robot>", std::string(arm).replace(arm.find("type=\"revolute\""), 15, "type=\"planar\""))),
            "robot.urdf: joint 'arm' is on no leg and of a type that cannot be held (revolute, continuous and prismatic can)");
  EXPECT_EQ(refusal(edited("<origin xyz=\"0 0 0\"/>\n    <axis xyz=\"0 -1 0\"/>", "<origin xyz=\"0 0 0.1\"/>\n    <axis xyz=\"0 -1 0\"/>")),
            "robot.urdf: joint 'left_hip_pitch': the hip's two joints must share their origin (one universal joint), "
            "or the link between them must have a mass (two hinges)");
  EXPECT_EQ(refusal(edited("effort=\"150\"", "effort=\"0\"")),
            "robot.urdf: joint 'left_hip_roll': its effort (the motor's torque ceiling) must be positive");
  EXPECT_EQ(refusal(edited("</robot>", "  <joint name=\"loop\" type=\"fixed\"><parent link=\"right_foot\"/><child link=\"left_foot\"/></joint>\n</robot>")),
            "robot.urdf: link 'left_foot' is the child of two joints ('left_foot_fixed', 'loop'): a loop in the kinematic tree");
  EXPECT_EQ(error_of([] { (void)load_urdf_body("/nonexistent/robot.urdf"); }), "/nonexistent/robot.urdf: cannot be read");
}

}  // namespace
}  // namespace bipedevo
