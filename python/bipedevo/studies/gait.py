#!/usr/bin/python3
"""Gait analysis of a bipedevo trace (bipedevo-worker --eval G.json --trace T.csv).

Computes, from the trace alone: footfalls, left/right alternation, hip-pitch phase lag, step
length and stance duration per foot, duty factor, lateral drift, heading change, path
straightness, and the spread of successive returns to a Poincare section (a limit cycle has a
small one). `walks_stably` applies criterion v1 and `walks_v2` criterion v2, with the value of
each of its tests and the posture beside it (docs/MODEL.md, "Is it walking?" and "... Criterion v2").

    bipedevo gait TRACE.csv [--steps N] [--json]
"""
from __future__ import annotations

import argparse
import bisect
import csv
import json
import math
import statistics
import sys

from collections.abc import Iterable
from typing import Any

import numpy as np

# The criterion for "walks stably" (docs/MODEL.md): all of these over the evaluated trace.
MIN_ALTERNATION = 0.8          # share of successive footfalls in the second half that switch foot
MIN_FOOTFALLS_PER_FOOT = 10    # in the second half of the trace
MIN_PROGRESS_UL = 1.0          # forward waist progress over the second half
MAX_CYCLE_SPREAD = 0.25        # mean joint-space distance (rad) between successive section returns
TOGETHER_STEPS = 3             # two feet landing this close are one two-footed landing (a hop)
# Criterion v2 (docs/MODEL.md, "Is it walking? Criterion v2"); lengths in leg lengths L, times as
# shares of a stride, so that any body and time step is judged alike.
MIN_PHASE_S = 0.05             # shorter runs of (no) contact are flicker, not a swing (stance)
MIN_SWING_SHARE = 0.2          # of the stride
MIN_CLEARANCE_L = 0.02         # the swing foot's highest lowest point above the ground
MIN_STRIDE_L = 0.1             # the foot's forward displacement from one step to its next
MIN_PROGRESS_PER_STRIDE_L = 0.1
ANTI_PHASE_DEG = (135.0, 225.0)
MIN_DUTY_FACTOR = 0.5          # above it: walking, not running
MAX_FLIGHT_ROWS = 1            # consecutive rows with both feet off
# The settings that make an evaluation noisy (ModelConfig::noisy_evaluation): waist noise,
# pushes, friction changes.
NOISE_SETTINGS = ("evaluation_noise_force", "evaluation_push_force", "evaluation_friction_spread")
# bipedevo-worker --eval flags of the paper's re-run test: a genome evolved under any of them walks
# without them (its other recorded settings stay).
PAPER_TEST_FLAGS = [flag for setting in NOISE_SETTINGS for flag in ("--" + setting.replace("_", "-"), "0")] + [
    "--evaluation-clean-trials", "0"]


# A trace's columns by name (bipedevo-worker --trace), and an analysis (analyse's dict).
Columns = dict[str, list[float]]
Analysis = dict[str, Any]


def load(path: str) -> Columns:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    columns = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return columns


def touchdowns(contact):
    """Indices where a foot's contact goes from -1 to +1 (the first row counts if in contact)."""
    events = []
    previous = 1.0  # Sec. 3.3: both feet start on the ground
    for i, c in enumerate(contact):
        if c > 0 and previous <= 0:
            events.append(i)
        previous = c
    return events


def stance_runs(contact):
    """Lengths (rows) of the contiguous runs in contact."""
    runs, length = [], 0
    for c in contact:
        if c > 0:
            length += 1
        elif length:
            runs.append(length)
            length = 0
    if length:
        runs.append(length)
    return runs


def dominant_period(signal):
    """Period (rows) of the strongest autocorrelation peak after the first zero crossing."""
    x = np.asarray(signal, dtype=float)
    n = len(x)
    x = x - x.mean()
    energy = float(x @ x)
    if energy < 1e-12 or n < 8:
        return None
    # r[k] is the autocorrelation at lag k + 1, for lags 1 .. n // 2 - 1.
    r = np.correlate(x, x, mode="full")[n:n - 1 + n // 2] / energy
    negative = np.flatnonzero(r < 0)
    if len(negative) == 0:
        return None
    after = r[negative[0] + 1:]
    candidates = np.where(after >= 0, after, -np.inf)
    if len(candidates) == 0 or not np.isfinite(candidates.max()):
        return None
    k = int(np.argmax(candidates))
    best = float(candidates[k])
    return int(negative[0] + 1 + k + 1) if best > 0.2 else None


def phase_lag_degrees(a, b, period):
    """Lag of b behind a, as a share of the period, in degrees [0, 360)."""
    a0 = np.asarray(a, dtype=float)
    b0 = np.asarray(b, dtype=float)
    n = len(a0)
    a0, b0 = a0 - a0.mean(), b0 - b0.mean()
    r = [float(a0[:n - lag] @ b0[lag:]) for lag in range(period)]
    return 360.0 * int(np.argmax(r)) / period


def alternation_of(events, first=0):
    """Share of successive footfalls at or after row `first` that switch foot.

    `events` are (row, "L" | "R") touchdowns in row order. Landings of both feet within
    TOGETHER_STEPS are one two-footed landing, never a switch.
    """
    feet = []
    for k, (i, foot) in enumerate(events):
        together = any(abs(j - i) <= TOGETHER_STEPS and f != foot for j, f in events[max(0, k - 1):k + 2])
        if i >= first:
            feet.append("B" if together else foot)
    switches = sum(1 for a, b in zip(feet, feet[1:]) if a != b and "B" not in (a, b))
    return switches / (len(feet) - 1) if len(feet) > 1 else 0.0


def debounced(contact, min_rows):
    """Contact without flicker: runs of no contact shorter than MIN_ROWS join the stances around
    them, then runs of contact shorter than MIN_ROWS join the swings around them."""
    down = [c > 0 for c in contact]
    for value in (False, True):
        i = 0
        while i < len(down):
            j = i
            while j < len(down) and down[j] == down[i]:
                j += 1
            # A short run of `value` between runs of the other value (or at the trace's end) joins them.
            if down[i] == value and j - i < min_rows and 0 < i and j < len(down):
                down[i:j] = [not value] * (j - i)
            i = j
    return down


def runs_of(flags, value):
    """(start, end) row ranges (end exclusive) of the runs where FLAGS equals VALUE."""
    runs, start = [], None
    for i, f in enumerate(list(flags) + [not value]):
        if f == value and start is None:
            start = i
        elif f != value and start is not None:
            runs.append((start, i))
            start = None
    return runs


def median(values):
    return float(np.median(values)) if len(values) else None


def debounced_contact(columns, name):
    """A foot's contact without flicker (criterion v2's MIN_PHASE_S)."""
    time = columns["time"]
    dt = time[1] - time[0] if len(time) > 1 else 0.0
    return debounced(columns[f"{name}_contact"], max(1, round(MIN_PHASE_S / dt)) if dt > 0 else 1)


def steps_of(down, first=0):
    """The rows from FIRST on where the debounced contact DOWN goes from swing to stance."""
    return [i for i in range(max(1, first), len(down)) if down[i] and not down[i - 1]]


def foot_v2(columns, name, down, half, leg, dt):
    """Criterion v2's per-foot measures over the second half, from the debounced contact DOWN."""
    steps = steps_of(down, half)
    strides = list(zip(steps, steps[1:]))
    swings = [(a, b) for a, b in runs_of(down, False) if a >= half and b < len(down)]
    clearance = columns[f"{name}_foot_clearance"]
    x = columns[f"{name}_foot_x"]
    swing_shares = [sum(min(b, e) - max(a, s) for a, b in swings if a < e and b > s) / (e - s) for s, e in strides]
    return {
        "steps": len(steps),
        "stride_period_s": median([(e - s) * dt for s, e in strides]),
        "swing_share": median(swing_shares),
        "clearance_L": median([max(clearance[a:b]) / leg for a, b in swings]),
        "stride_length_L": median([(x[e] - x[s]) / leg for s, e in strides]),
        "duty_factor": sum(down[half:]) / max(1, len(down) - half),
        "strides": len(strides),
    }, steps


def longest_flight(left, right, first):
    """The longest run of rows from FIRST on with both feet off (raw contacts)."""
    longest = length = 0
    for lc, rc in zip(left[first:], right[first:]):
        length = length + 1 if lc <= 0 and rc <= 0 else 0
        longest = max(longest, length)
    return longest


def least_swing(signals):
    """Half the range of the least-moving of SIGNALS (each a non-empty list): a pair's hip pitch
    swing, the posture measure beside criterion v2."""
    return min((max(p) - min(p)) / 2 for p in signals)


def criterion_v2(columns: Columns, completed: bool, hip_lag_deg: float | None) -> dict[str, Any]:
    """Criterion v2 (docs/MODEL.md): each test's value and verdict, the verdict, and the posture.
    HIP_LAG_DEG is the second half's hip pitch phase lag (analyse's, the same measure)."""
    rows = len(columns["step"])
    dt = columns["time"][1] - columns["time"][0] if rows > 1 else 0.0
    half = rows // 2
    leg = columns["waist_height"][0]
    feet, steps = {}, {}
    for name in ("left", "right"):
        feet[name], steps[name] = foot_v2(columns, name, debounced_contact(columns, name), half, leg, dt)
    events = sorted([(i, "L") for i in steps["left"]] + [(i, "R") for i in steps["right"]])
    x = columns["waist_sagittal"]
    strides = (feet["left"]["strides"] + feet["right"]["strides"]) / 2
    lp, rp = columns["left_hip_pitch"][half:], columns["right_hip_pitch"][half:]
    joints = [f"{s}_{j}" for s in ("left", "right") for j in ("hip_roll", "hip_pitch", "knee")]
    returns = [[columns[j][i] for j in joints] for i in steps["left"]]
    gaps = [math.dist(a, b) for a, b in zip(returns, returns[1:])]

    def per_foot(key):
        values = [feet[n][key] for n in ("left", "right")]
        return None if None in values else min(values)

    values = {
        "steps_per_foot": min(feet["left"]["steps"], feet["right"]["steps"]),
        "alternation": alternation_of(events),
        "swing_share": per_foot("swing_share"),
        "clearance_L": per_foot("clearance_L"),
        "stride_length_L": per_foot("stride_length_L"),
        "progress_per_stride_L": (x[-1] - x[half]) / strides / leg if strides else None,
        "hip_pitch_phase_lag_deg": hip_lag_deg,
        "duty_factor": per_foot("duty_factor"),
        "flight_rows": longest_flight(columns["left_contact"], columns["right_contact"], half),
        "cycle_spread_rad": sum(gaps) / len(gaps) if gaps else None,
    }
    bars = {
        "steps_per_foot": lambda v: v >= MIN_FOOTFALLS_PER_FOOT,
        "alternation": lambda v: v >= MIN_ALTERNATION,
        "swing_share": lambda v: v >= MIN_SWING_SHARE,
        "clearance_L": lambda v: v >= MIN_CLEARANCE_L,
        "stride_length_L": lambda v: v >= MIN_STRIDE_L,
        "progress_per_stride_L": lambda v: v >= MIN_PROGRESS_PER_STRIDE_L,
        "hip_pitch_phase_lag_deg": lambda v: ANTI_PHASE_DEG[0] <= v <= ANTI_PHASE_DEG[1],
        "duty_factor": lambda v: v > MIN_DUTY_FACTOR,
        "flight_rows": lambda v: v <= MAX_FLIGHT_ROWS,
        "cycle_spread_rad": lambda v: v <= MAX_CYCLE_SPREAD,
    }
    failed = [] if completed else ["completed"]
    failed += [k for k, v in values.items() if v is None or not bars[k](v)]
    knees = columns["left_knee"][half:] + columns["right_knee"][half:]
    posture = {
        "mean_knee_rad": sum(knees) / len(knees) if knees else None,
        "waist_height_L": sum(columns["waist_height"][half:]) / max(1, rows - half) / leg,
        "hip_pitch_swing_rad": least_swing((lp, rp)) if lp else None,
    }
    return {"walks": not failed, "failed": failed, "values": values, "posture": posture, "feet": feet}


def foot_stats(columns, name, half, dt):
    """Criterion v1's per-foot measures from the raw contact."""
    contact = columns[f"{name}_contact"]
    down = touchdowns(contact)
    xs = [columns[f"{name}_foot_x"][i] for i in down]
    strides = [b - a for a, b in zip(xs, xs[1:])]
    runs = stance_runs(contact)
    return {
        "footfalls": len(down),
        "footfalls_second_half": sum(1 for i in down if i >= half),
        "stride_length_ul": sum(strides) / len(strides) if strides else 0.0,
        "stance_duration_s": dt * sum(runs) / len(runs) if runs else 0.0,
        "duty_factor": sum(1 for c in contact if c > 0) / len(contact),
    }


def mean_posture(postures: Iterable[dict[str, float]]) -> tuple[float, float]:
    """The mean knee angle (rad) and waist height (L) of criterion v2's postures."""
    postures = list(postures)
    return (statistics.mean(p["mean_knee_rad"] for p in postures),
            statistics.mean(p["waist_height_L"] for p in postures))


def walks_stably_v1(result: Analysis) -> bool:
    """Criterion v1 (docs/MODEL.md, "Is it walking?") of an analysis."""
    return bool(
        result["completed"]
        and result["alternation"] >= MIN_ALTERNATION
        and min(result["left"]["footfalls_second_half"], result["right"]["footfalls_second_half"]) >= MIN_FOOTFALLS_PER_FOOT
        and result["progress_second_half_ul"] >= MIN_PROGRESS_UL
        and result["cycle_spread_rad"] is not None and result["cycle_spread_rad"] <= MAX_CYCLE_SPREAD)


def analyse(columns: Columns, requested_steps: int | None = None) -> Analysis:
    rows = len(columns["step"])
    dt = columns["time"][1] - columns["time"][0] if rows > 1 else 0.0
    half = rows // 2
    left, right = columns["left_contact"], columns["right_contact"]
    events = sorted([(i, "L") for i in touchdowns(left)] + [(i, "R") for i in touchdowns(right)])
    # Steady state: the second half, as for every other measure of the criterion. The paper's own
    # walkers settle "after a transient phase where the foot placement is irregular" (Sec. 5).
    alternation = alternation_of(events, first=half)

    x, y = columns["waist_sagittal"], columns["waist_lateral"]
    path = sum(math.hypot(x[i + 1] - x[i], y[i + 1] - y[i]) for i in range(rows - 1))
    net = math.hypot(x[-1] - x[0], y[-1] - y[0])

    # Hip pitch phase lag over the second half (steady state); anti-phase is 180 degrees.
    lp, rp = columns["left_hip_pitch"][half:], columns["right_hip_pitch"][half:]
    period = dominant_period(lp)
    lag = phase_lag_degrees(lp, rp, period) if period else None

    # Poincare section: the state at each left touchdown in the second half.
    joints = [f"{s}_{j}" for s in ("left", "right") for j in ("hip_roll", "hip_pitch", "knee")]
    returns = [[columns[j][i] for j in joints] for i in touchdowns(left) if i >= half]
    gaps = [math.dist(a, b) for a, b in zip(returns, returns[1:])]
    spread = sum(gaps) / len(gaps) if gaps else None

    result = {
        "rows": rows,
        "completed": requested_steps is None or rows >= requested_steps,
        "footfalls": len(events),
        "alternation": alternation,
        "alternation_whole_trace": alternation_of(events),
        "hip_pitch_period_s": period * dt if period else None,
        "hip_pitch_phase_lag_deg": lag,
        "left": foot_stats(columns, "left", half, dt),
        "right": foot_stats(columns, "right", half, dt),
        "distance_ul": x[-1] - x[0],
        "progress_second_half_ul": x[-1] - x[half],
        "lateral_drift_ul": y[-1] - y[0],
        "heading_change_rad": columns["waist_heading"][-1] - columns["waist_heading"][0],
        "straightness": net / path if path > 0 else 0.0,
        # How far the course veers in the steady state: sideways per forward ul over the second half.
        "veer_second_half": abs(y[-1] - y[half]) / (x[-1] - x[half]) if x[-1] > x[half] else None,
        "cycle_spread_rad": spread,
    }
    result["walks_stably"] = walks_stably_v1(result)
    result["v2"] = criterion_v2(columns, result["completed"], lag)
    result["walks_v2"] = result["v2"]["walks"]
    return result


# Gaits of four legs (front left, front right, hind left, hind right, a body's leg order): the
# phase of each foot's footfalls after the front left's, in cycles, for front right, hind left, hind
# right (Hildebrand's gait diagrams; a four-beat walk's feet fall a quarter cycle apart).
QUADRUPED_GAITS = {
    "trot": (0.5, 0.5, 0.0),         # diagonal pairs together
    "pace": (0.5, 0.0, 0.5),         # lateral pairs together
    "bound": (0.0, 0.5, 0.5),        # front pair, then hind pair
    "pronk": (0.0, 0.0, 0.0),        # all four together
    "lateral-sequence walk": (0.5, 0.75, 0.25),   # LH, LF, RH, RF
    "diagonal-sequence walk": (0.5, 0.25, 0.75),  # LH, RF, RH, LF
}
MAX_GAIT_DISTANCE = 0.125  # cycles: a foot further than this from every template's phase is no named gait


def leg_names(columns):
    """The legs of a trace, in the body's order (the columns NAME_contact)."""
    return [k[:-len("_contact")] for k in columns if k.endswith("_contact")]


def circular_distance(a, b):
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


def footfall_phase(reference, steps, period):
    """The mean phase (cycles, [0, 1)) of the footfalls STEPS after the last footfall of REFERENCE
    before each, over a stride of PERIOD rows: a circular mean, None without footfalls to compare."""
    angles = []
    for t in steps:
        k = bisect.bisect_right(reference, t)  # REFERENCE is in row order
        if k:
            angles.append(2 * math.pi * ((t - reference[k - 1]) / period % 1.0))
    if not angles:
        return None
    phase = math.atan2(sum(map(math.sin, angles)), sum(map(math.cos, angles))) / (2 * math.pi)
    return phase % 1.0


def limbs(columns, completed):
    """The gait analysis over N feet (docs/MODEL.md, "Bodies beyond the biped"), second half of the
    trace: per foot criterion v2's measures (steps, swing share, clearance, stride length, duty
    factor); the phase of each foot's footfalls after the first foot's; for four legs the nearest
    gait of QUADRUPED_GAITS; and whether it walks: completed, every foot passes v2's per-foot bars,
    progress per stride, no flight (every foot off) longer than MAX_FLIGHT_ROWS."""
    names = leg_names(columns)
    rows = len(columns["step"])
    dt = columns["time"][1] - columns["time"][0] if rows > 1 else 0.0
    half = rows // 2
    leg = columns["waist_height"][0]
    feet, steps, down = {}, {}, {}
    for name in names:
        down[name] = debounced_contact(columns, name)
        feet[name], steps[name] = foot_v2(columns, name, down[name], half, leg, dt)
    reference = steps[names[0]]
    period = median([b - a for a, b in zip(reference, reference[1:])])
    phases = [0.0 if period else None] + [footfall_phase(reference, steps[n], period) if period else None
                                         for n in names[1:]]
    gait, distance = "none", None
    if len(names) == 4 and None not in phases:
        distance, gait = min((max(circular_distance(p, t) for p, t in zip(phases[1:], template)), name)
                             for name, template in QUADRUPED_GAITS.items())
        if distance > MAX_GAIT_DISTANCE:
            gait = f"none (nearest {gait})"
    flight = longest = 0
    for i in range(half, rows):
        flight = flight + 1 if all(columns[f"{n}_contact"][i] <= 0 for n in names) else 0
        longest = max(longest, flight)
    x = columns["waist_sagittal"]
    strides = sum(feet[n]["strides"] for n in names) / len(names)
    progress = (x[-1] - x[half]) / strides / leg if strides else None
    per_foot = {
        "steps": lambda f: f["steps"] >= MIN_FOOTFALLS_PER_FOOT,
        "swing_share": lambda f: f["swing_share"] is not None and f["swing_share"] >= MIN_SWING_SHARE,
        "clearance_L": lambda f: f["clearance_L"] is not None and f["clearance_L"] >= MIN_CLEARANCE_L,
        "stride_length_L": lambda f: f["stride_length_L"] is not None and f["stride_length_L"] >= MIN_STRIDE_L,
        "duty_factor": lambda f: f["duty_factor"] > MIN_DUTY_FACTOR,
    }
    failed = [] if completed else ["completed"]
    failed += [f"{n}: {k}" for n in names for k, bar in per_foot.items() if not bar(feet[n])]
    every_foot = not any(":" in f for f in failed)
    if progress is None or progress < MIN_PROGRESS_PER_STRIDE_L:
        failed.append("progress_per_stride_L")
    if longest > MAX_FLIGHT_ROWS:
        failed.append("flight_rows")
    return {"legs": names, "feet": feet, "down": down, "phases": phases, "stride_period_s": period * dt if period else None,
            "gait": gait, "gait_distance": distance,
            "duty_factor": sum(feet[n]["duty_factor"] for n in names) / len(names), "flight_rows": longest,
            "progress_per_stride_L": progress, "every_foot_steps": every_foot, "walks": not failed, "failed": failed}


# The gait descriptors, in the order bipedevo's results carry them (common/sim/gait_descriptors.h).
DESCRIPTORS = ("phase_lag", "step_frequency", "stride_length", "duty_factor", "knee_angle", "waist_height", "veer")


def descriptors(columns: Columns, result: Analysis | None = None) -> dict[str, float | None]:
    """The gait descriptors of a trace (docs/MODEL.md, "Gait descriptors"): what bipedevo-worker
    --eval prints as "descriptors" for the same walk, None where the walk does not define one.
    RESULT is the trace's analysis, if already made."""
    result = result or analyse(columns)
    feet = result["v2"]["feet"]
    rows = len(columns["step"])
    dt = columns["time"][1] - columns["time"][0] if rows > 1 else 0.0
    tail = rows - rows // 2

    def both(key):
        values = [feet[n][key] for n in ("left", "right")]
        return None if None in values else (values[0] + values[1]) / 2

    return {
        "phase_lag": result["hip_pitch_phase_lag_deg"],
        "step_frequency": (feet["left"]["steps"] + feet["right"]["steps"]) / (tail * dt) if dt > 0 else None,
        "stride_length": both("stride_length_L"),
        "duty_factor": both("duty_factor"),
        "knee_angle": result["v2"]["posture"]["mean_knee_rad"],
        "waist_height": result["v2"]["posture"]["waist_height_L"],
        "veer": result["veer_second_half"],
    }


def mean_veer(results):
    """Mean steady-state veer of several analyses (those that have one), or None."""
    veers = [r["veer_second_half"] for r in results if r["veer_second_half"] is not None]
    return sum(veers) / len(veers) if veers else None


def veer_text(results):
    """mean_veer of several analyses for a table: "0.056", or "-" when none has one."""
    veer = mean_veer(results)
    return "-" if veer is None else f"{veer:.3f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace")
    parser.add_argument("--steps", type=int, help="steps requested (a shorter trace ended early)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        result = analyse(load(args.trace), args.steps)
    except (OSError, ValueError, KeyError) as error:
        print(f"bipedevo gait: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:28s} {value}")
    return 0

