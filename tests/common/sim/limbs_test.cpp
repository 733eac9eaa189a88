// Bodies beyond the biped: the committed quadruped (docs/bodies/quadruped.urdf) reads as four legs in
// pairs, its genome layout comes from it, each pair's legs run their pair's weights, and what does
// not fit a body of pairs of legs is refused by name; the committed hexapod reads as three pairs.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/sim/evaluation.h"
#include "common/sim/urdf_body.h"
#include "tests/error_of.h"

namespace bipedevo {
namespace {

using testing_support::error_of;

const std::string kQuadruped = std::string(BIPEDEVO_BODIES_DIR) + "/quadruped.urdf";

std::shared_ptr<const BodyPlan> quadruped() { return std::make_shared<const BodyPlan>(load_urdf_body(kQuadruped)); }

// The committed decoupled quadruped of seed 1 (data/studies/quadruped/): a genome that walks.
std::vector<double> walker() {
  const GenomeFile file =
      load_genome_file(std::string(BIPEDEVO_DATA_DIR) + "/studies/quadruped/decoupled-seed1/best.json");
  return file.genes;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<double> genome(int length, double seed) {
  std::vector<double> genes;
  for (int i = 0; i < length; ++i) genes.push_back(round_gene(std::sin(seed + 1.7 * i)));
  return genes;
}

// Records each step's state.
class States final : public TraceSink {
 public:
  void record(const TraceRow& row) override { rows.push_back(row.state); }
  std::vector<BipedState> rows;
};

TEST(Limbs, TheQuadrupedReadsAsTwoPairsOfLegsAndBackAsTheSameBody) {
  const auto body = quadruped();
  ASSERT_EQ(body->leg_count(), 4);
  EXPECT_EQ(body->pairs(), 2);
  std::vector<std::string> names;
  for (const PlanLeg& leg : body->legs) names.push_back(leg.name());
  EXPECT_EQ(names, (std::vector<std::string>{"front_left", "front_right", "hind_left", "hind_right"}));
  EXPECT_EQ(body->bodies.size(), 9u);
  EXPECT_EQ(body->joints.size(), 8u);
  EXPECT_TRUE(body_from_urdf(to_urdf(*body), "again.urdf") == *body);
}

TEST(Limbs, TheGenomeLayoutComesFromTheBody) {
  EXPECT_EQ(layout_for(Controller::kDecoupled, 2).genes(), 2 * 51 + 3 + 12);
  EXPECT_EQ(layout_for(Controller::kContralateral, 2).genes(), 2 * 67 + 3 + 12);
  EXPECT_EQ(layout_for(Controller::kGlobal, 2).genes(), 2 * 63 + 3 + 12);
  EXPECT_EQ(layout_for(Controller::kDecoupled).genes(), 60);  // the paper's biped, as ever
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 10, .model = {}, .body = quadruped()};
  EXPECT_EQ(genome_layout(settings).genes(), 117);
  EXPECT_EQ(error_of([] { (void)layout_for(Controller::kMonolithic, 2); }),
            "the monolithic controller drives the paper's biped only (one pair of legs), not 2 pairs");
  EXPECT_EQ(error_of([&] { (void)evaluate_genome(genome(60, 1), settings); }),
            "genome for controller decoupled on a body with 2 pairs of legs must have 117 genes, got 60");
}

TEST(Limbs, EveryFootIsSensedAndEachPairRunsItsOwnWeights) {
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 400, .model = {}, .body = quadruped()};
  const std::vector<double> genes = walker();
  States states;
  const EvaluationResult walk = evaluate_genome(genes, settings, &states);
  ASSERT_EQ(walk.steps, 400);
  EXPECT_EQ(states.rows.front().legs, 4);
  // The trace's fourth foot is the hind right's, where the body put it.
  EXPECT_LT(states.rows.front().foot[3].x, 0);
  EXPECT_LT(states.rows.front().foot[3].y, 0);

  auto changed = [&](int gene) {
    std::vector<double> other = genes;
    other[static_cast<std::size_t>(gene)] = other[static_cast<std::size_t>(gene)] > 0 ? -0.5 : 0.5;
    return evaluate_genome(other, settings);
  };
  const GenomeLayout layout = genome_layout(settings);
  // A hind network's output weight: the hind legs read the second block.
  EXPECT_NE(changed(layout.network_weights() + layout.input_weights() + layout.recurrent_weights()).fitness, walk.fitness);
  // A morphology gene: not used on a body from a file.
  const EvaluationResult same = changed(layout.morphology_offset());
  EXPECT_EQ(same.fitness, walk.fitness);
  EXPECT_EQ(same.steps, walk.steps);
}

TEST(Limbs, TheLeftAndRightLegsOfAPairWithMirroredStartsMoveAlike) {
  // One weight block per pair: with each pair's initial commands mirrored, the left and right legs
  // of a pair get the same commands while the body stays symmetric (its first steps).
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 60, .model = {}, .body = quadruped()};
  std::vector<double> genes = walker();
  const int first = genome_layout(settings).initial_commands_offset();
  for (int pair = 0; pair < 2; ++pair) {
    const int left = first + 6 * pair, right = left + 3;  // left: knee, roll, pitch; right: pitch, roll, knee
    genes[static_cast<std::size_t>(right)] = genes[static_cast<std::size_t>(left + 2)];
    genes[static_cast<std::size_t>(right + 1)] = genes[static_cast<std::size_t>(left + 1)];
    genes[static_cast<std::size_t>(right + 2)] = genes[static_cast<std::size_t>(left)];
  }
  States states;
  (void)evaluate_genome(genes, settings, &states);
  ASSERT_GE(states.rows.size(), 30u);
  for (std::size_t step = 0; step < 30; ++step) {
    for (int pair = 0; pair < 2; ++pair) {
      for (int joint = 0; joint < 3; ++joint) {
        EXPECT_NEAR(states.rows[step].angle_rad[2 * pair][joint], states.rows[step].angle_rad[2 * pair + 1][joint], 1e-6)
            << "step " << step << " pair " << pair << " joint " << joint;
      }
    }
  }
}

TEST(Limbs, WhatDoesNotFitPairsOfLegsIsRefusedByName) {
  const std::string text = text_of(kQuadruped);
  auto without = [&](const std::string& line) {
    std::string t = text;
    const std::size_t at = t.find(line);
    EXPECT_NE(at, std::string::npos) << line;
    return t.erase(at, line.size());
  };
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(without("<foot pair=\"hind\" side=\"right\" link=\"hind_right_foot\"/>"), "q.urdf"); }),
            "q.urdf: <bipedevo> must name a left and a right foot of pair 'hind' (<foot side=... link=.../>)");
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 10, .model = {}, .descriptors = true,
                              .body = quadruped()};
  EXPECT_EQ(error_of([&] { (void)evaluate_genome(genome(117, 1), settings); }),
            "the gait descriptors are a biped's; body 'quadruped' has 4 legs");
  // Limits that differ between legs are refused when the body is read (by the master, before any
  // worker sees it), not by the workers one genome at a time. A knee that bends the other way with
  // the same limits (its axis reversed) is a body of the same ranges.
  std::string elbows = text;
  const std::string knee = "<joint name=\"front_right_knee\"";
  const std::size_t limit = elbows.find("lower=\"-1.5707963267948966\" upper=\"0\"", elbows.find(knee));
  ASSERT_NE(limit, std::string::npos);
  elbows.replace(limit, std::string("lower=\"-1.5707963267948966\" upper=\"0\"").size(),
                 "lower=\"0\" upper=\"1.5707963267948966\"");
  EXPECT_EQ(error_of([&] { (void)body_from_urdf(elbows, "q.urdf"); }),
            "q.urdf: body 'quadruped', front_right leg: its joint limits differ from the front_left leg's (the "
            "networks map every leg onto the same ranges)");
  const BodyPlan reversed = load_urdf_body(std::string(BIPEDEVO_BODIES_DIR) + "/quadruped-elbows.urdf");
  EXPECT_EQ(reversed.knee(0).axis1, (Vec3{0, 1, 0}));
  EXPECT_EQ(reversed.knee(2).axis1, (Vec3{0, -1, 0}));
  EXPECT_EQ(reversed.knee(0).range1, reversed.knee(2).range1);
}

TEST(Limbs, AJointsVelocityLimitCapsItsMotorsSpeed) {
  std::string text;
  {
    std::ifstream in(kQuadruped);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Every knee's limit velocity 0 (none) -> 0.5 rad/s.
  const std::string knee_limit = "<limit lower=\"-1.5707963267948966\" upper=\"0\" effort=\"150\" velocity=\"0\"/>";
  std::string limited = text;
  int knees = 0;
  for (std::size_t at = limited.find(knee_limit); at != std::string::npos; at = limited.find(knee_limit, at)) {
    limited.replace(at, knee_limit.size(), "<limit lower=\"-1.5707963267948966\" upper=\"0\" effort=\"150\" velocity=\"0.5\"/>");
    ++knees;
  }
  ASSERT_EQ(knees, 4);
  const auto slow = std::make_shared<const BodyPlan>(body_from_urdf(limited, "slow.urdf"));
  EXPECT_EQ(slow->knee(2).speed1, 0.5);
  EXPECT_EQ(slow->hip(2).speed1, 0.0);
  EXPECT_TRUE(body_from_urdf(to_urdf(*slow), "again.urdf") == *slow);  // written and read back

  auto fastest_knee = [&](std::shared_ptr<const BodyPlan> body) {
    EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 400, .model = {}, .body = body};
    States states;
    (void)evaluate_genome(walker(), settings, &states);
    double fastest = 0;
    for (const BipedState& s : states.rows) {
      for (int leg = 0; leg < 4; ++leg) fastest = std::max(fastest, std::abs(s.velocity_rad_s[leg][2]));
    }
    return fastest;
  };
  const double free = fastest_knee(quadruped());
  const double capped = fastest_knee(slow);
  // The motor's target speed is capped; impacts and the stops can still move a knee faster
  // (measured: 0.84 rad/s at the peak, against 3.36 without the limit).
  EXPECT_GT(free, 2.0);
  EXPECT_LT(capped, 2 * 0.5) << "free " << free;
}

// Three pairs: the committed hexapod (docs/bodies/hexapod.urdf, the quadruped with a middle pair)
// reads as six legs pair by pair, its genome holds three weight blocks, and every foot is sensed;
// a fourth pair (eight feet) is more than a body takes, named.
TEST(Limbs, AHexapodIsThreePairsAndAFourthPairIsRefused) {
  const std::string text = text_of(std::string(BIPEDEVO_BODIES_DIR) + "/hexapod.urdf");
  const auto body = std::make_shared<const BodyPlan>(body_from_urdf(text, "hexapod.urdf"));
  ASSERT_EQ(body->leg_count(), 6);
  std::vector<std::string> names;
  for (const PlanLeg& leg : body->legs) names.push_back(leg.name());
  EXPECT_EQ(names, (std::vector<std::string>{"front_left", "front_right", "middle_left", "middle_right", "hind_left",
                                             "hind_right"}));
  EXPECT_TRUE(body_from_urdf(to_urdf(*body), "again.urdf") == *body);
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 300, .model = {}, .body = body};
  EXPECT_EQ(genome_layout(settings).genes(), 3 * 51 + 3 + 18);
  States states;
  const EvaluationResult result = evaluate_genome(genome(174, 2), settings, &states);
  ASSERT_FALSE(states.rows.empty());
  EXPECT_EQ(states.rows.front().legs, 6);
  for (int leg = 0; leg < 6; ++leg) EXPECT_TRUE(states.rows.front().contact[leg]) << "leg " << leg;  // all start down
  EXPECT_EQ(evaluate_genome(genome(174, 2), settings).fitness, result.fitness);

  // An eighth foot: the middle pair again, as a fourth pair "extra".
  std::string eight = text;
  const std::string middle_feet = "<foot pair=\"middle\" side=\"left\" link=\"middle_left_foot\"/>";
  eight.insert(eight.find(middle_feet), "<foot pair=\"extra\" side=\"left\" link=\"middle_left_foot\"/>"
                                        "<foot pair=\"extra\" side=\"right\" link=\"middle_right_foot\"/>");
  const std::string refused = error_of([&] { (void)body_from_urdf(eight, "eight.urdf"); });
  EXPECT_NE(refused.find("more than 6 feet"), std::string::npos) << refused;
}

}  // namespace
}  // namespace bipedevo
