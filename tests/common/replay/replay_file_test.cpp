// The replay payload: its header, its frames (poses as ODE has them), its page.
#include "common/replay/replay_file.h"

#include <cstring>

#include <gtest/gtest.h>

#include "master/ga.h"

namespace bipedevo {
namespace {

struct Parsed {
  nlohmann::json header;
  std::vector<float> frames;
};

Parsed parse(const std::string& payload) {
  std::uint32_t length = 0;
  std::memcpy(&length, payload.data(), 4);
  Parsed p{nlohmann::json::parse(payload.substr(4, length)), {}};
  const std::size_t start = (4 + length + 3) / 4 * 4;
  p.frames.resize((payload.size() - start) / 4);
  std::memcpy(p.frames.data(), payload.data() + start, p.frames.size() * 4);
  return p;
}

TEST(Base64, EncodesAsRfc4648) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\xfe", 3)), "/wD+");
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Random random(4);
    std::uint64_t next_id = 0;
    genome.genes = random_population(1, 60, random, next_id)[0].genes;
    genome.origin = "a test </script> genome";
  }
  GenomeFile genome;
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 300, .model = ModelConfig{}};
};

// time, 5 bodies x 7, 2 contacts, 6 angles, 6 motor outputs.
constexpr int kBipedStride = 1 + 5 * 7 + 2 + 6 + 6;

TEST_F(ReplayTest, OneFramePerStepWithEveryBodyPoseAndTheEvaluationsResult) {
  ReplayRecorder recorder(settings.model.time_step_s);
  const EvaluationResult result = evaluate_genome(genome.genes, settings, &recorder);
  const Parsed p = parse(recorder.payload(replay_about(genome, settings, result)));
  ASSERT_EQ(p.header["stride"], kBipedStride);
  EXPECT_EQ(p.frames.size(), static_cast<std::size_t>(result.steps) * kBipedStride);
  EXPECT_EQ(recorder.frames(), static_cast<std::size_t>(result.steps));
  EXPECT_EQ(p.header["about"]["fitness"], result.fitness);
  EXPECT_EQ(p.header["about"]["stop"], to_string(result.stop));
  EXPECT_EQ(p.header["time_step_s"], settings.model.time_step_s);
  // 11 geoms: waist cylinder + 2 sockets; per leg: upper cylinder + knee socket, lower cylinder + foot.
  ASSERT_EQ(p.header["shapes"].size(), 11u);
  int feet = 0;
  for (const auto& shape : p.header["shapes"]) feet += shape["foot"].get<bool>() ? 1 : 0;
  EXPECT_EQ(feet, 2);
  // Frame 0: time of step 1, unit quaternions, the waist at about its initial height.
  EXPECT_FLOAT_EQ(p.frames[0], static_cast<float>(settings.model.time_step_s));
  for (int b = 0; b < 5; ++b) {
    const float* q = &p.frames[static_cast<std::size_t>(1 + b * 7 + 3)];
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
  }
  EXPECT_NEAR(p.frames[3], p.header["waist_height"].get<double>(), 0.05);
}

// The header carries the task's ground as the viewer draws it: the terrain's name, a slope's
// angle, the boxes of steps, the height grid of bumps (at the heights the simulation's ground has).
TEST_F(ReplayTest, TheHeaderCarriesTheTasksGround) {
  const auto ground = [&](const ModelConfig& model) {
    EvaluationSettings s = settings;
    s.model = model;
    s.steps = 5;
    ReplayRecorder recorder(model.time_step_s);
    const EvaluationResult result = evaluate_genome(genome.genes, s, &recorder);
    return parse(recorder.payload(replay_about(genome, s, result))).header["ground"];
  };
  const nlohmann::json flat = ground(ModelConfig{});
  EXPECT_EQ(flat["terrain"], "flat");
  EXPECT_TRUE(flat["boxes"].empty());
  EXPECT_FALSE(flat.contains("grid"));
  ModelConfig steps;
  steps.terrain = Terrain::kSteps;
  steps.step_count = 3;
  steps.step_height_ul = 0.05;
  const nlohmann::json stairs = ground(steps);
  ASSERT_EQ(stairs["boxes"].size(), 4u);  // the start's platform and 3 steps
  const auto& top = stairs["boxes"][3];
  EXPECT_NEAR(top["position"][2].get<double>() + top["sides"][2].get<double>() / 2, 0.15, 1e-12);
  ModelConfig bumps;
  bumps.terrain = Terrain::kBumps;
  bumps.terrain_length_ul = 10;
  const nlohmann::json field = ground(bumps);
  const auto& grid = field["grid"];
  ASSERT_EQ(grid["heights"].size(), grid["columns"].get<std::size_t>() * grid["rows"].get<std::size_t>());
  const Ground world(bumps);
  const std::size_t at = 5 * grid["columns"].get<std::size_t>() + 40;
  EXPECT_NEAR(grid["heights"][at].get<double>(),
              world.height(grid["x0"].get<double>() + 40 * grid["dx"].get<double>(),
                                    grid["y0"].get<double>() + 5 * grid["dy"].get<double>()), 1e-7);
  ModelConfig slope;
  slope.terrain = Terrain::kSlope;
  slope.slope_deg = 5;
  EXPECT_EQ(ground(slope)["slope_deg"], 5.0);
}

TEST_F(ReplayTest, RecordingPosesDoesNotChangeTheEvaluation) {
  ReplayRecorder recorder(settings.model.time_step_s);
  const EvaluationResult with = evaluate_genome(genome.genes, settings, &recorder);
  const EvaluationResult without = evaluate_genome(genome.genes, settings);
  EXPECT_EQ(with.fitness, without.fitness);  // bit for bit
  EXPECT_EQ(with.steps, without.steps);
}

TEST_F(ReplayTest, ThePageIsSelfContainedAndItsTitleEscaped) {
  const std::string html = replay_html(record_replay(genome, settings), "walk <b>&</b>");
  EXPECT_NE(html.find("walk &lt;b>&amp;&lt;/b>"), std::string::npos);
  // Nothing fetched from a network (three.js names the XHTML namespace URL, which is not a request;
  // the browser test opens the page offline).
  for (const char* fetch : {"src=\"http", "href=\"http", "src=\"//", "url(http", "import(\"http"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
  EXPECT_NE(html.find("id=\"replay-data\""), std::string::npos);
  // The only </script> are the page's own two closing tags.
  std::size_t closes = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++closes;
  EXPECT_EQ(closes, 2u);
}

}  // namespace
}  // namespace bipedevo
