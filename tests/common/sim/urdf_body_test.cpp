// Bodies as URDF: the paper's biped written and read back is the same body, its world walks the
// same walk, and every file that is not a body of the paper's topology is refused by name.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

TEST(UrdfBody, RefusesWhatIsNotABodyOfThePaperTopologyNamingTheProblem) {
  EXPECT_EQ(refusal("<robot name=\"x\">\n  <link name=\"a\" =/>\n</robot>"), "robot.urdf: not XML: Error reading Attributes. (line 2, column 18)");
  EXPECT_NE(refusal("<robot name=\"x\"><joint name=\"j\" type=\"revolute\"/></robot>").find("robot.urdf: not a URDF robot: "),
            std::string::npos);
  EXPECT_EQ(refusal(edited("</bipedevo>", "</other>", edited("<bipedevo>", "<other>"))),
            "robot.urdf: no <bipedevo> element naming its feet and where it starts");
  EXPECT_EQ(refusal(edited("    <foot side=\"right\" link=\"right_foot\"/>\n", "")),
            "robot.urdf: <bipedevo> must name a left and a right foot (<foot side=... link=.../>)");
  EXPECT_EQ(refusal(edited("link=\"left_foot\"/>", "link=\"toe\"/>")),
            "robot.urdf: the left foot names a link that is not there: 'toe'");
  EXPECT_EQ(refusal(edited("name=\"left_knee\" type=\"revolute\"", "name=\"left_knee\" type=\"continuous\"")),
            "robot.urdf: joint 'left_knee': a continuous joint has no limits, and the networks map onto the limits");
  EXPECT_EQ(refusal(edited("name=\"left_knee\" type=\"revolute\"", "name=\"left_knee\" type=\"prismatic\"")),
            "robot.urdf: joint 'left_knee': its type is not supported (revolute and fixed joints are)");
  const std::string upper = "<link name=\"left_upper_leg\">\n    <inertial>";
  const std::string text = paper_urdf();
  const std::size_t from = text.find(upper) + upper.size() - 10;
  const std::size_t to = text.find("</inertial>", from) + 11;
  EXPECT_EQ(refusal(std::string(text).replace(from, to - from, "")),
            "robot.urdf: link 'left_upper_leg' needs an <inertial> with a mass");
  EXPECT_EQ(refusal(edited("<geometry><sphere radius=\"0.20000000000000001\"/>", "<geometry><mesh filename=\"a.stl\"/>")),
            "robot.urdf: link 'waist': a mesh collision is not supported (sphere, cylinder, box are)");
  EXPECT_EQ(refusal(edited("</robot>", "  <joint name=\"tail\" type=\"fixed\"><parent link=\"waist\"/><child link=\"tail\"/></joint>\n"
                                       "  <link name=\"tail\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n</robot>")),
            "robot.urdf: link 'tail' is fixed to 'waist' and has mass (a fixed link's mass is not merged)");
  EXPECT_EQ(refusal(edited("</robot>", "  <joint name=\"arm\" type=\"revolute\"><parent link=\"waist\"/><child link=\"arm\"/>"
                                       "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"0\"/></joint>\n  <link name=\"arm\"/>\n</robot>")),
            "robot.urdf: the trunk 'waist' must have one moving child (a hip) per foot named, 2, not 3");
  EXPECT_EQ(refusal(edited("<origin xyz=\"0 0 0\"/>\n    <axis xyz=\"0 -1 0\"/>", "<origin xyz=\"0 0 0.1\"/>\n    <axis xyz=\"0 -1 0\"/>")),
            "robot.urdf: joint 'left_hip_pitch': the hip's two joints must share their origin (one universal joint)");
  EXPECT_EQ(refusal(edited("effort=\"150\"", "effort=\"151\"")),
            "robot.urdf: the revolute joints' efforts differ (one torque ceiling for every motor)");
  EXPECT_EQ(refusal(edited("<origin xyz=\"0 0.80000000000000004 0\"/>\n    <axis", "<origin xyz=\"0 0.80000000000000004 0\" rpy=\"0 0 0.1\"/>\n    <axis")),
            "robot.urdf: joint 'left_hip_roll': a rotated joint origin (rpy) is not supported");
  EXPECT_EQ(refusal(edited("</robot>", "  <joint name=\"loop\" type=\"fixed\"><parent link=\"right_foot\"/><child link=\"left_foot\"/></joint>\n</robot>")),
            "robot.urdf: link 'left_foot' is the child of two joints ('left_foot_fixed', 'loop'): a loop in the kinematic tree");
  EXPECT_EQ(error_of([] { (void)load_urdf_body("/nonexistent/robot.urdf"); }), "/nonexistent/robot.urdf: cannot be read");
}

}  // namespace
}  // namespace bipedevo
