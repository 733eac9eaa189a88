"""bipedevo.studies.gait on synthetic traces with known answers."""
import math
import unittest

from bipedevo.studies import gait

DT = 0.008


LEG = 3.6  # the standing waist height of the default model (ul)


def trace(n, left_contact, right_contact, x, y, heading=lambda i: 0.0, pitch=lambda i, side: 0.0, lift=0.2,
          knee=lambda i: 0.0):
    """Columns of a synthetic trace: contact and path given as functions of the step; a foot off the
    ground clears it by LIFT."""
    c = {k: [] for k in ["step", "time", "waist_sagittal", "waist_lateral", "waist_height", "waist_heading",
                         "left_contact", "right_contact", "left_foot_x", "right_foot_x", "left_foot_clearance",
                         "right_foot_clearance"]}
    for side in ("left", "right"):
        for joint in ("hip_roll", "hip_pitch", "knee"):
            c[f"{side}_{joint}"] = []
    for i in range(n):
        c["step"].append(i)
        c["time"].append((i + 1) * DT)
        c["waist_sagittal"].append(x(i))
        c["waist_lateral"].append(y(i))
        c["waist_heading"].append(heading(i))
        c["left_contact"].append(left_contact(i))
        c["right_contact"].append(right_contact(i))
        c["left_foot_x"].append(x(i))
        c["right_foot_x"].append(x(i))
        c["waist_height"].append(LEG)
        c["left_foot_clearance"].append(0.0 if left_contact(i) > 0 else lift)
        c["right_foot_clearance"].append(0.0 if right_contact(i) > 0 else lift)
        for side in ("left", "right"):
            c[f"{side}_hip_roll"].append(0.0)
            c[f"{side}_hip_pitch"].append(pitch(i, side))
            c[f"{side}_knee"].append(knee(i))
    return c


PERIOD = 50  # steps per gait cycle


def left_down(i):
    return 1.0 if (i % PERIOD) < 30 else -1.0       # stance 30 of 50 steps


def right_down(i):
    return 1.0 if ((i + 25) % PERIOD) < 30 else -1.0  # the same, half a cycle later


def swing(i, side):
    phase = 2 * math.pi * i / PERIOD + (0 if side == "left" else math.pi)
    return 0.3 * math.sin(phase)


def straight(n, left_contact, right_contact, pitch=swing):
    """A trace walking straight ahead at 0.002 ul per step with the given contacts."""
    return trace(n, left_contact, right_contact, x=lambda i: 0.002 * i, y=lambda i: 0.0, pitch=pitch)


class Gait(unittest.TestCase):
    def test_a_perfectly_alternating_gait_walks_stably(self):
        r = gait.analyse(straight(2000, left_down, right_down), 2000)
        self.assertEqual(r["alternation"], 1.0)
        self.assertEqual(r["left"]["footfalls"], 2000 // PERIOD - 1)  # the first stance is the start
        self.assertAlmostEqual(r["left"]["duty_factor"], 0.6, places=2)
        self.assertAlmostEqual(r["left"]["stance_duration_s"], 30 * DT, delta=DT)
        self.assertAlmostEqual(r["hip_pitch_phase_lag_deg"], 180.0, delta=360 / PERIOD)
        self.assertAlmostEqual(r["hip_pitch_period_s"], PERIOD * DT, delta=DT)
        self.assertAlmostEqual(r["left"]["stride_length_ul"], 0.002 * PERIOD, places=6)
        self.assertAlmostEqual(r["straightness"], 1.0, places=6)
        self.assertEqual(r["veer_second_half"], 0.0)
        self.assertLess(r["cycle_spread_rad"], 1e-9)
        self.assertTrue(r["walks_stably"])

    def test_hopping_does_not_alternate(self):
        hop = lambda i: 1.0 if (i % PERIOD) < 30 else -1.0  # noqa: E731
        c = trace(2000, hop, hop, x=lambda i: 0.002 * i, y=lambda i: 0.0, pitch=lambda i, s: swing(i, "left"))
        r = gait.analyse(c, 2000)
        self.assertEqual(r["alternation"], 0.0)
        self.assertAlmostEqual(r["hip_pitch_phase_lag_deg"], 0.0, delta=360 / PERIOD)
        self.assertEqual(r["left"]["footfalls"], r["right"]["footfalls"])
        self.assertFalse(r["walks_stably"])

    def test_an_irregular_start_that_settles_into_alternation_walks_stably(self):
        # The first 800 of 2000 steps shuffle: the right foot taps twice for each left footfall.
        shuffle_right = lambda i: 1.0 if (i % (PERIOD // 2)) < 15 else -1.0  # noqa: E731
        r = gait.analyse(straight(2000, left_down, lambda i: shuffle_right(i) if i < 800 else right_down(i)), 2000)
        self.assertLess(r["alternation_whole_trace"], 0.8)
        self.assertEqual(r["alternation"], 1.0)
        self.assertTrue(r["walks_stably"])

    def test_alternation_that_decays_into_hopping_is_not_stable(self):
        hop = lambda i: 1.0 if (i % PERIOD) < 30 else -1.0  # noqa: E731
        r = gait.analyse(straight(2000, left_down, lambda i: right_down(i) if i < 1000 else hop(i)), 2000)
        self.assertGreater(r["alternation_whole_trace"], 0.4)
        self.assertEqual(r["alternation"], 0.0)
        self.assertFalse(r["walks_stably"])

    def test_one_foot_stepping_alone_does_not_alternate(self):
        c = trace(2000, left_down, lambda i: 1.0, x=lambda i: 0.002 * i, y=lambda i: 0.0)
        r = gait.analyse(c, 2000)
        self.assertEqual(r["alternation"], 0.0)
        self.assertFalse(r["walks_stably"])

    def test_a_curved_path_is_less_straight_and_drifts(self):
        radius = 5.0
        angle = lambda i: 0.5 * math.pi * i / 1999  # noqa: E731  a quarter circle
        c = trace(2000, left_down, right_down, x=lambda i: radius * math.sin(angle(i)),
                  y=lambda i: radius * (1 - math.cos(angle(i))), heading=angle, pitch=swing)
        r = gait.analyse(c, 2000)
        self.assertAlmostEqual(r["straightness"], (2 * math.sqrt(2) / math.pi), places=3)  # chord / arc
        self.assertAlmostEqual(r["lateral_drift_ul"], radius, places=6)
        self.assertAlmostEqual(r["heading_change_rad"], math.pi / 2, places=6)
        # Second half, from 45 to 90 degrees of the arc: sideways R cos 45, forward R (1 - cos 45).
        self.assertAlmostEqual(r["veer_second_half"], math.cos(math.pi / 4) / (1 - math.cos(math.pi / 4)), places=2)

    def test_a_trace_that_ended_early_is_not_stable(self):
        r = gait.analyse(straight(1500, left_down, right_down), 2000)
        self.assertFalse(r["completed"])
        self.assertFalse(r["walks_stably"])

    def test_standing_still_is_not_walking(self):
        c = trace(2000, lambda i: 1.0, lambda i: 1.0, x=lambda i: 0.0, y=lambda i: 0.0)
        r = gait.analyse(c, 2000)
        self.assertEqual(r["footfalls"], 0)
        self.assertFalse(r["walks_stably"])


WALK_SPEED = 0.01  # ul per row: a stride of 0.5 ul (0.14 L) in a period of 50 rows


def walker(n, left_contact=left_down, right_contact=right_down, pitch=swing, **kw):
    """A synthetic walk that criterion v2 passes unless a test changes one of its parts."""
    return trace(n, left_contact, right_contact, x=lambda i: WALK_SPEED * i, y=lambda i: 0.0, pitch=pitch, **kw)


class CriterionV2(unittest.TestCase):
    def failed(self, columns, steps=2000):
        r = gait.analyse(columns, steps)
        return r, r["v2"]["failed"]

    def test_an_alternating_walk_with_swing_clearance_and_anti_phase_hips_walks(self):
        r, failed = self.failed(walker(2000))
        self.assertEqual(failed, [])
        self.assertTrue(r["walks_v2"])
        v = r["v2"]["values"]
        self.assertAlmostEqual(v["swing_share"], 20 / PERIOD, places=6)
        self.assertAlmostEqual(v["stride_length_L"], WALK_SPEED * PERIOD / LEG, places=6)
        self.assertAlmostEqual(v["duty_factor"], 0.6, places=2)
        self.assertAlmostEqual(v["hip_pitch_phase_lag_deg"], 180.0, delta=360 / PERIOD)
        self.assertEqual(v["flight_rows"], 0)

    def test_the_frozen_joint_shuffle_passes_v1_and_fails_v2(self):
        # Joints frozen, both feet down but for alternating one-row lifts every 100 rows, the body
        # creeping 1.1 ul over the second half (issue 33's counter-example to v1).
        lifts = lambda offset: lambda i: -1.0 if i % 100 == offset else 1.0  # noqa: E731
        c = trace(2000, lifts(0), lifts(50), x=lambda i: 2.2 * i / 2000, y=lambda i: 0.0, lift=0.006)
        r, failed = self.failed(c)
        self.assertTrue(r["walks_stably"])
        self.assertFalse(r["walks_v2"])
        for test in ("steps_per_foot", "hip_pitch_phase_lag_deg"):
            self.assertIn(test, failed)

    def test_a_staggered_hop_with_two_airborne_rows_fails_v2(self):
        # Each foot off 25 of 50 rows, the right half a cycle minus two rows after the left: landings
        # alternate, but both feet are off for two rows each half cycle.
        left = lambda i: -1.0 if (i % PERIOD) >= 25 else 1.0  # noqa: E731
        right = lambda i: -1.0 if ((i + 2) % PERIOD) < 25 else 1.0  # noqa: E731
        r, failed = self.failed(walker(2000, left, right))
        self.assertTrue(r["walks_stably"])
        self.assertIn("flight_rows", failed)
        self.assertEqual(r["v2"]["values"]["flight_rows"], 2)

    def test_in_phase_hips_fail_v2(self):
        r, failed = self.failed(walker(2000, pitch=lambda i, side: swing(i, "left")))
        self.assertEqual(failed, ["hip_pitch_phase_lag_deg"])

    def test_hips_36_degrees_apart_fail_v2(self):
        apart = lambda i, side: 0.3 * math.sin(2 * math.pi * i / PERIOD + (0 if side == "left" else math.pi / 5))  # noqa: E731
        r, failed = self.failed(walker(2000, pitch=apart))
        self.assertTrue(r["walks_stably"])
        self.assertEqual(failed, ["hip_pitch_phase_lag_deg"])

    def test_a_one_legged_hop_fails_v2(self):
        hop = lambda i: 1.0 if (i % PERIOD) < 30 else -1.0  # noqa: E731
        r, failed = self.failed(walker(2000, hop, lambda i: -1.0))
        for test in ("steps_per_foot", "alternation", "duty_factor"):
            self.assertIn(test, failed)

    def test_a_foot_that_scuffs_instead_of_lifting_fails_v2(self):
        r, failed = self.failed(walker(2000, lift=0.01))
        self.assertEqual(failed, ["clearance_L"])

    def test_contact_flicker_in_stance_is_not_a_step(self):
        # One-row flickers in the middle of each stance: the same walk.
        flicker = lambda down: lambda i: -1.0 if (i % PERIOD) == 10 else down(i)  # noqa: E731
        r, failed = self.failed(walker(2000, flicker(left_down), right_down))
        self.assertEqual(failed, [])
        self.assertEqual(r["v2"]["values"]["steps_per_foot"], r["v2"]["feet"]["right"]["steps"])

    def test_posture_is_reported(self):
        r, _ = self.failed(walker(2000, knee=lambda i: -1.1))
        self.assertAlmostEqual(r["v2"]["posture"]["mean_knee_rad"], -1.1, places=6)
        self.assertAlmostEqual(r["v2"]["posture"]["waist_height_L"], 1.0, places=6)
        self.assertAlmostEqual(r["v2"]["posture"]["hip_pitch_swing_rad"], 0.3, places=2)

    def test_a_walk_that_ended_early_fails_v2(self):
        r, failed = self.failed(walker(1500))
        self.assertIn("completed", failed)


QUAD_LEGS = ("front_left", "front_right", "hind_left", "hind_right")


def quadruped(n, offsets, duty=0.6, speed=0.02, lift=0.2):
    """A four-legged trace: foot k is down for DUTY of each PERIOD-step cycle, starting OFFSETS[k]
    cycles after the front left; the trunk moves SPEED ul per step and every foot with it."""
    c = {k: [] for k in ["step", "time", "waist_sagittal", "waist_lateral", "waist_height", "waist_heading"]}
    for leg in QUAD_LEGS:
        for key in ("contact", "foot_x", "foot_clearance"):
            c[f"{leg}_{key}"] = []
    for i in range(n):
        c["step"].append(i)
        c["time"].append((i + 1) * DT)
        c["waist_sagittal"].append(speed * i)
        c["waist_lateral"].append(0.0)
        c["waist_height"].append(3.4)
        c["waist_heading"].append(0.0)
        for leg, offset in zip(QUAD_LEGS, offsets):
            down = ((i / PERIOD - offset) % 1.0) < duty
            c[f"{leg}_contact"].append(1.0 if down else -1.0)
            c[f"{leg}_foot_x"].append(speed * i)
            c[f"{leg}_foot_clearance"].append(0.0 if down else lift)
    return c


class Limbs(unittest.TestCase):
    def test_each_named_gait_is_recognised_from_its_footfalls(self):
        for name, (fr, hl, hr) in gait.QUADRUPED_GAITS.items():
            r = gait.limbs(quadruped(2000, (0.0, fr, hl, hr), duty=0.8 if "walk" in name else 0.6), completed=True)
            self.assertEqual(r["gait"], name)
            self.assertLess(r["gait_distance"], 0.03, name)
            self.assertEqual(r["legs"], list(QUAD_LEGS))

    def test_a_trot_with_every_foot_stepping_walks(self):
        r = gait.limbs(quadruped(2000, (0.0, 0.5, 0.5, 0.0)), completed=True)
        self.assertTrue(r["walks"], r["failed"])
        self.assertAlmostEqual(r["duty_factor"], 0.6, places=2)
        self.assertAlmostEqual(r["stride_period_s"], PERIOD * DT, delta=DT)

    def test_a_bound_with_a_flight_phase_does_not_walk(self):
        # Front pair down for 0.4 of the cycle, hind pair half a cycle later: every foot off 0.1 + 0.1.
        r = gait.limbs(quadruped(2000, (0.0, 0.0, 0.5, 0.5), duty=0.4), completed=True)
        self.assertEqual(r["gait"], "bound")
        self.assertFalse(r["walks"])
        self.assertIn("flight_rows", r["failed"])

    def test_a_shuffle_on_three_planted_feet_does_not_walk(self):
        # Only the front left foot steps; the others stay down and the trunk creeps.
        c = quadruped(2000, (0.0, 0.5, 0.5, 0.0), speed=0.002)
        for leg in QUAD_LEGS[1:]:
            c[f"{leg}_contact"] = [1.0] * 2000
            c[f"{leg}_foot_clearance"] = [0.0] * 2000
        r = gait.limbs(c, completed=True)
        self.assertFalse(r["walks"])
        self.assertFalse(r["every_foot_steps"])
        self.assertTrue(any(f.startswith("hind_right") for f in r["failed"]), r["failed"])
        self.assertEqual(r["gait"], "none")

    def test_footfalls_between_the_templates_are_no_named_gait(self):
        r = gait.limbs(quadruped(2000, (0.0, 0.3, 0.6, 0.15)), completed=True)
        self.assertTrue(r["gait"].startswith("none (nearest"), r["gait"])

    def test_the_biped_trace_has_two_legs_and_no_four_legged_gait(self):
        r = gait.limbs(straight(2000, left_down, right_down), completed=True)
        self.assertEqual(r["legs"], ["left", "right"])
        self.assertAlmostEqual(r["phases"][1], 0.5, delta=0.02)
        self.assertEqual(r["gait"], "none")


if __name__ == "__main__":
    unittest.main()
