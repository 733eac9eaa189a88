#!/usr/bin/python3
"""tools/gait.py on synthetic traces with known answers."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import gait  # noqa: E402

DT = 0.008


def trace(n, left_contact, right_contact, x, y, heading=lambda i: 0.0, pitch=lambda i, side: 0.0):
    """Columns of a synthetic trace: contact and path given as functions of the step."""
    c = {k: [] for k in ["step", "time", "waist_sagittal", "waist_lateral", "waist_heading", "left_contact",
                         "right_contact", "left_foot_x", "right_foot_x"]}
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
        for side in ("left", "right"):
            c[f"{side}_hip_roll"].append(0.0)
            c[f"{side}_hip_pitch"].append(pitch(i, side))
            c[f"{side}_knee"].append(0.0)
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


if __name__ == "__main__":
    unittest.main()
