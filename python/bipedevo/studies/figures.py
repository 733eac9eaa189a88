#!/usr/bin/python3
"""The paper's figures (Fig. 4-17) from bipedevo's outputs: stats.csv, genome files, traces.

Used by python/bipedevo/studies/experiment.py; each function writes one PNG and returns its path. From the command
line, one genome's own set (footprints, foot contacts, phase plots, motor outputs, body), made on
demand rather than committed:

    bipedevo figures GENOME.json [--steps 5000] [--out DIR]
"""
from __future__ import annotations

import csv
import functools
import json
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .. import paths
from . import gait
from . import rerun

JOINTS = [("hip_roll", "hip roll"), ("hip_pitch", "hip pitch"), ("knee", "knee")]
SIDES = [("left", "left"), ("right", "right")]


def _save(fig, path):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _top_down(ax, title):
    """Axes of a view from above: sagittal x across, lateral y up, to scale."""
    ax.set_xlabel("sagittal x (ul)")
    ax.set_ylabel("lateral y (ul)")
    ax.set_title(title)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)


def fitness_curves(runs, title, path):
    """Fig. 4 / 11: best fitness per generation, one line per run. runs: [(label, stats.csv)]."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, stats in runs:
        with open(stats, newline="") as f:
            rows = list(csv.DictReader(f))
        ax.plot([int(r["generation"]) for r in rows], [float(r["best"]) for r in rows], label=label)
    ax.set_xlabel("generation")
    ax.set_ylabel("best fitness (ul)")
    ax.set_title(title)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return _save(fig, path)


STOPS = ("completed", "fell", "twisted", "running", "unstable")


def read_run(folder: str) -> tuple[str, list[dict[str, str]]]:
    """A run folder's per-generation rows: ("ga", stats.csv rows) or ("map-elites", qd.csv rows)."""
    for kind, name in (("ga", "stats.csv"), ("map-elites", "qd.csv")):
        path = os.path.join(folder, name)
        if os.path.exists(path):
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
            if not rows:
                raise ValueError(f"{path}: no rows yet")
            return kind, rows
    raise ValueError(f"{folder}: not a run folder (no stats.csv or qd.csv)")


def run_figure(folders: list[str], path: str) -> None:
    """A finished or running run, or several on one chart: best (solid), mean and median (dashed,
    dotted) per generation and the first run's stop reasons (GA runs); best and QD-score per batch
    (MAP-Elites runs)."""
    runs = [(os.path.basename(os.path.normpath(f)), *read_run(f)) for f in folders]
    kinds = {kind for _, kind, _ in runs}
    if len(kinds) > 1:
        raise ValueError("a GA run and a MAP-Elites run cannot share a chart: plot them apart")
    ga = kinds == {"ga"}
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for name, _, rows in runs:
        x = [int(r["generation" if ga else "batch"]) for r in rows]
        line, = axes[0].plot(x, [float(r["best"]) for r in rows], label=f"{name}: best")
        if ga:
            axes[0].plot(x, [float(r["mean"]) for r in rows], "--", color=line.get_color(), lw=0.8, label=f"{name}: mean")
            axes[0].plot(x, [float(r["median"]) for r in rows], ":", color=line.get_color(), lw=0.8, label=f"{name}: median")
        else:
            axes[1].plot(x, [float(r["qd_score"]) for r in rows], color=line.get_color(), label=f"{name}: QD-score")
    axes[0].set_ylabel("fitness (ul)")
    axes[0].legend(fontsize=6)
    axes[0].grid(alpha=0.3)
    if ga:
        # Stop reasons of the generation's evaluations, as shares, for the first run (the others' lines would hide it).
        name, _, rows = runs[0]
        x = [int(r["generation"]) for r in rows]
        totals = [max(1, sum(int(r[s]) for s in STOPS)) for r in rows]
        axes[1].stackplot(x, *[[int(r[s]) / t for r, t in zip(rows, totals)] for s in STOPS], labels=STOPS, alpha=0.8)
        axes[1].set_ylabel(f"stop reasons ({name})")
        axes[1].set_ylim(0, 1)
        axes[1].set_xlabel("generation")
    else:
        axes[1].set_ylabel("QD-score (ul)")
        axes[1].set_xlabel("batch")
    axes[1].legend(fontsize=6, loc="upper right")
    axes[1].grid(alpha=0.3)
    axes[0].set_title(", ".join(name for name, _, _ in runs), fontsize=9)
    return _save(fig, path)


def trajectories(traces, title, path):
    """Fig. 5 / 12: top-down waist paths of each run's best. traces: [(label, columns)]."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for label, c in traces:
        ax.plot(c["waist_sagittal"], c["waist_lateral"], label=label)
        ax.plot(c["waist_sagittal"][-1], c["waist_lateral"][-1], "k.", ms=4)
    _top_down(ax, title)
    ax.legend(fontsize=7)
    return _save(fig, path)


def footprints(columns, title, path):
    """Fig. 7 / 14: where each foot touched down."""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for side, marker in (("left", "o"), ("right", "s")):
        down = gait.touchdowns(columns[f"{side}_contact"])
        ax.plot([columns[f"{side}_foot_x"][i] for i in down], [columns[f"{side}_foot_y"][i] for i in down], marker,
                mfc="none", ms=4, ls="none", label=side)
    _top_down(ax, title)
    ax.legend(fontsize=8)
    return _save(fig, path)


def contact_timeline(columns, title, path, start=1000, length=400):
    """Fig. 8 / 15: dark bars while each foot is on the ground, over a brief interval."""
    rows = len(columns["step"])
    start = min(start, max(0, rows - length))
    end = min(rows, start + length)
    t = columns["time"]
    fig, ax = plt.subplots(figsize=(7, 2.2))
    for y, side in ((1, "left"), (0, "right")):
        contact = columns[f"{side}_contact"]
        i = start
        while i < end:
            if contact[i] > 0:
                j = i
                while j < end and contact[j] > 0:
                    j += 1
                ax.plot([t[i], t[j - 1]], [y, y], "k-", lw=6, solid_capstyle="butt")
                i = j
            else:
                i += 1
    ax.set_yticks([0, 1], ["right", "left"])
    ax.set_ylim(-0.6, 1.6)
    ax.set_xlabel("time (s)")
    ax.set_title(title)
    return _save(fig, path)


def phase_plots(columns, title, path):
    """Fig. 9 / 16: theta vs theta-dot of every joint in steady state (second half)."""
    half = len(columns["step"]) // 2
    fig, axes = plt.subplots(2, 3, figsize=(9, 5.5))
    for r, (side, side_label) in enumerate(SIDES):
        for k, (joint, joint_label) in enumerate(JOINTS):
            ax = axes[r][k]
            ax.plot(columns[f"{side}_{joint}"][half:], columns[f"{side}_{joint}_vel"][half:], lw=0.5)
            ax.set_title(f"{side_label} {joint_label}", fontsize=9)
            ax.set_xlabel("theta (rad)", fontsize=8)
            ax.set_ylabel("theta-dot (rad/s)", fontsize=8)
            ax.tick_params(labelsize=7)
    fig.suptitle(title)
    return _save(fig, path)


def motor_outputs(columns, title, path, start=1000, length=400):
    """Fig. 10 / 17: the right leg's motor neuron outputs over a brief interval."""
    rows = len(columns["step"])
    start = min(start, max(0, rows - length))
    end = min(rows, start + length)
    t = columns["time"][start:end]
    fig, axes = plt.subplots(3, 1, figsize=(7, 5), sharex=True)
    for ax, name, label in zip(axes, ["right_hip_pitch_motor", "right_hip_roll_motor", "right_knee_motor"],
                               ["hip pitch", "hip roll", "knee"]):
        ax.plot(t, columns[name][start:end])
        ax.set_ylabel(label, fontsize=8)
        ax.set_ylim(-1.05, 1.05)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    return _save(fig, path)




@functools.lru_cache(maxsize=None)
def describe(genome_path):
    """What the genome means under its settings, from the binary itself (bipedevo-worker --describe);
    asked once per file (the report and the figures ask for the same genomes)."""
    output = subprocess.run([paths.program("bipedevo-worker"), "--describe", genome_path], check=True, capture_output=True, text=True).stdout
    return json.loads(output)


def walker_gif(genome_path, steps, path):
    """The walker itself: its 3D replay rendered headless to an animated GIF (bipedevo-worker --video)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    subprocess.run([paths.program("bipedevo-worker"), "--eval", genome_path, "--steps", str(steps), "--video", path, "--video-size", "360x200",
                    "--video-fps", "10"], check=True, capture_output=True, text=True)
    return path


LABELS = {"decoupled": "decoupled", "global": "global sensing", "contralateral": "contralateral connections",
          "monolithic": "monolithic network"}


def body(genome_path, title, path):
    """Fig. 6 / 13: the evolved body, frontal view, to scale (radii from the morphology genes)."""
    described = describe(genome_path)
    socket = described["body"]["socket_radius_ul"]
    foot = described["body"]["foot_radius_ul"]
    length = described["body"]["limb_length_ul"]
    lower, upper, waist = (described["morphology"][f"{part}_radius_ul"] for part in ("lower_leg", "upper_leg", "waist"))
    knee_z, hip_z = foot + length, foot + 2 * length
    fig, ax = plt.subplots(figsize=(4, 4.5))
    ax.add_patch(plt.Rectangle((-length / 2, hip_z - waist), length, 2 * waist, color="tab:blue"))
    for y in (-length / 2, length / 2):
        ax.add_patch(plt.Rectangle((y - upper, knee_z), 2 * upper, length, color="tab:orange"))
        ax.add_patch(plt.Rectangle((y - lower, foot), 2 * lower, length, color="tab:green"))
        for z in (hip_z, knee_z):
            ax.add_patch(plt.Circle((y, z), socket, color="0.3"))
        ax.add_patch(plt.Circle((y, foot), foot, color="0.6"))
    ax.axhline(0, color="k", lw=1)
    ax.set_xlim(-length, length)
    ax.set_ylim(-0.2, hip_z + 0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("lateral (ul)")
    ax.set_ylabel("height (ul)")
    ax.set_title(f"{title}\nradii: lower leg {lower:.3f}, upper leg {upper:.3f}, waist {waist:.3f} ul", fontsize=9)
    return _save(fig, path)


def run_set(columns, genome, title, folder):
    """One run's own figures, into FOLDER: footprints, contacts, phase plots, motor outputs, body."""
    os.makedirs(folder, exist_ok=True)
    footprints(columns, f"Footprints, {title}", os.path.join(folder, "footprints.png"))
    contact_timeline(columns, f"Foot contacts, {title}", os.path.join(folder, "contacts.png"))
    phase_plots(columns, f"Phase plots, {title}", os.path.join(folder, "phase.png"))
    motor_outputs(columns, f"Motor outputs, {title}", os.path.join(folder, "motor.png"))
    body(genome, title, os.path.join(folder, "body.png"))


def main():
    import argparse
    import sys
    import tempfile
    parser = argparse.ArgumentParser(description="One genome's own set of figures, made on demand")
    parser.add_argument("genome")
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--out", help="folder (default: the genome's folder)")
    args = parser.parse_args()
    try:
        with tempfile.TemporaryDirectory() as scratch:
            trace = os.path.join(scratch, "trace.csv")
            rerun.paper_test(args.genome, args.steps, trace)
            columns = gait.load(trace)
        out = args.out or os.path.dirname(os.path.abspath(args.genome))
        run_set(columns, args.genome, os.path.basename(out), out)
    except (OSError, ValueError, subprocess.CalledProcessError) as error:
        print(f"bipedevo figures: {error}", file=sys.stderr)
        return 2
    print(f"figures in {out}")
    return 0

