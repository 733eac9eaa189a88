#!/usr/bin/python3
"""A second robot: does per-limb decoupling walk a quadruped (docs/bodies/quadruped.urdf), and with
which gait? (docs/studies/quadruped.md)

    bipedevo quadruped run [--controllers decoupled,contralateral,global,body-mirrored-global] [--seeds 1-6]
        [--runs runs/quadruped] [--docs data/studies/quadruped] [--workers 2] [--bin DIR] [--generations 100]
        [--body docs/bodies/quadruped.urdf]
    bipedevo quadruped report [--docs data/studies/quadruped] [--figure docs/images/quadruped-gaits.png]
        [--write docs/studies/quadruped.md] [--body docs/bodies/quadruped.urdf] [--steps 5000]

run: each controller's seeds one after another on the service: a master (--body, the paper's GA
settings, population 200 and 2000 steps, for 100 generations) and --workers real bipedevo-worker processes
over ZeroMQ on loopback (a stopped run resumes from its checkpoint; a seed whose best is under
--docs is not run again); each finished run's config.json, stats.csv and best.json are copied to
DOCS/<controller>-seed<N>/. report: each best re-evaluated (its recorded fitness, bit for bit), then
walked 5000 steps (the paper's test; --steps N: an N-step walk) and judged by the gait analysis
over N feet (gait.py limbs): which feet are down, each foot's steps, the phase of each foot's
footfalls against the first foot's, the gait it is nearest (trot, pace, bound, pronk, the two
four-beat walks) and whether every foot walks.
"""
import argparse
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile

from .. import paths
from . import gait
from . import rerun
from .study_files import parse_seeds

TOP = paths.top()
BODY = os.path.join(TOP, "docs", "bodies", "quadruped.urdf")
# The arms: a name (its runs' folders NAME-seedN), the master's controller and its model flags.
# decoupled and contralateral: the first study's; global (the paper's second controller) and
# body-mirrored-global (the global sensing of the biped's global headline pipeline: inputs that
# repeat with the gait) pre-registered after it (docs/studies/preregistration-quadruped-global.md,
# docs/studies/preregistration-quadruped-body-mirrored-global.md).
ARMS = {
    "decoupled": ("decoupled", []),
    "contralateral": ("contralateral", []),
    "global": ("global", []),
    "body-mirrored-global": ("global", ["--heading-input", "mirrored", "--global-position-frame", "body"]),
}
CONTROLLERS = tuple(ARMS)
# The paper's GA (Sec. 4) and evaluation on the quadruped, for 100 generations (the paper: 300), so that
# the 12 runs fit one session on 2 cores (a run: ~5 min with 2 workers).
SETTINGS = ["--population", "200", "--steps", "2000"]
GENERATIONS = 100
KEPT = ("config.json", "stats.csv", "best.json")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_on_service(command, workers):
    """The master's COMMAND with WORKERS worker processes connected to it; the workers are stopped
    (by pid) once the master ends, whatever its outcome."""
    endpoint = f"tcp://127.0.0.1:{free_port()}"
    master = subprocess.Popen(command + ["--bind", endpoint])
    try:
        with rerun.workers(endpoint, workers):
            code = master.wait()
    except BaseException:
        master.terminate()
        master.wait()
        raise
    if code != 0:
        sys.exit(f"bipedevo quadruped: the master stopped with {code}: {' '.join(command)}")


def run(args):
    if args.bin:
        os.environ["BIPEDEVO_BIN"] = args.bin
    for controller in args.controllers.split(","):
        if controller not in CONTROLLERS:
            sys.exit(f"bipedevo quadruped: no arm {controller!r} here (known: {', '.join(CONTROLLERS)})")
        for seed in parse_seeds(args.seeds):
            name = f"{controller}-seed{seed}"
            out, keep = os.path.join(args.runs, name), os.path.join(args.docs, name)
            if os.path.exists(os.path.join(keep, "best.json")):
                print(f"[quadruped] {name}: committed earlier ({keep})", flush=True)
                continue
            # A run folder resumes (a longer --generations extends it: the same run as one that long).
            if os.path.exists(os.path.join(out, "checkpoint.json")):
                command = [paths.program("bipedevo-master"), "--resume", out, "--generations", str(args.generations)]
            else:
                master_controller, flags = ARMS[controller]
                command = [paths.program("bipedevo-master"), "--controller", master_controller, *flags, "--seed", str(seed), "--body", args.body,
                           *SETTINGS, "--generations", str(args.generations), "--out", out]
            command += ["--status-bind", "", "--log-level", "warn"]
            print(f"[quadruped] {name}: {' '.join(command[1:])} + {args.workers} workers", flush=True)
            run_on_service(command, args.workers)
            os.makedirs(keep, exist_ok=True)
            for f in KEPT:
                shutil.copyfile(os.path.join(out, f), os.path.join(keep, f))


# The walks are judged as the biped's are (criterion v2, docs/MODEL.md): over the paper's 5000-step
# test, the second half of the trace (10 s) being the steady state.
JUDGED_STEPS = 5000


def walk(best, body, steps=JUDGED_STEPS):
    """The best walked again on BODY (its URDF file) with a trace: its result and the N-feet gait analysis."""
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "trace.csv")
        out = subprocess.run([paths.program("bipedevo-worker"), "--eval", best, "--body", body, "--steps", str(steps), "--trace", trace],
                             check=True, capture_output=True, text=True).stdout
        result = json.loads(out)
        columns = gait.load(trace)
    return result, gait.limbs(columns, completed=result["stop"] == "completed"), columns


def report(args):
    runs = sorted(d for d in os.listdir(args.docs) if os.path.exists(os.path.join(args.docs, d, "best.json")))
    if not runs:
        sys.exit(f"bipedevo quadruped: no runs under {args.docs}")
    walks = {}
    for d in runs:
        best = os.path.join(args.docs, d, "best.json")
        recorded = json.load(open(best))["fitness"]
        again, _, _ = walk(best, args.body, steps=2000)
        if again["fitness"] != recorded:
            sys.exit(f"bipedevo quadruped: {best} walks {again['fitness']!r}, not its recorded {recorded!r}")
        result, limbs, columns = walk(best, args.body, steps=args.steps)
        if not walks:
            lines = header_lines(limbs["legs"], args.steps)
        phases = ", ".join("-" if p is None else f"{p:.2f}" for p in limbs["phases"][1:])
        lines.append(f"| {d} | {recorded:.2f} | {result['fitness']:.2f} | {result['stop']} | {limbs['gait']}"
                     + ("" if limbs["gait_distance"] is None else f" ({limbs['gait_distance']:.2f})")
                     + f" | {phases} | {limbs['duty_factor']:.2f} | "
                     + " ".join(str(f["steps"]) for f in limbs["feet"].values()) + " | "
                     + " ".join("-" if f["clearance_L"] is None else f"{f['clearance_L']:.3f}" for f in limbs["feet"].values())
                     + f" | {posture_text(columns, limbs['legs'])} | {swing_text(columns, limbs['legs'])} | {failed_text(limbs['failed'])} | {'yes' if limbs['walks'] else 'no'} |")
        walks[d] = (result, limbs, columns)
    lines += ["", f"| controller | runs | completed {args.steps} steps | every foot passes its bars | walks | nearest gaits | "
              f"distance over {args.steps} steps (ul): median, range |",
              "|---|---|---|---|---|---|---|"]
    for controller in sorted({d.rsplit("-seed", 1)[0] for d in walks}):
        mine = [(r, l) for d, (r, l, _) in walks.items() if d.rsplit("-seed", 1)[0] == controller]
        gaits = {}
        for _, l in mine:
            gaits[l["gait"]] = gaits.get(l["gait"], 0) + 1
        distances = sorted(r["fitness"] for r, _ in mine)
        median = statistics.median(distances)
        lines.append(f"| {controller} | {len(mine)} | {sum(r['stop'] == 'completed' for r, _ in mine)} | "
                     f"{sum(l['every_foot_steps'] for _, l in mine)} | {sum(l['walks'] for _, l in mine)} | "
                     + ", ".join(f"{g} x{n}" for g, n in sorted(gaits.items())) + f" | {median:.1f}, {distances[0]:.1f}-{distances[-1]:.1f} |")
    table = "\n".join(lines)
    print(table)
    if args.write:
        write_table(args.write, table, args.steps)
    if args.figure:
        figure(walks, args.figure)


def header_lines(legs, steps):
    """The first table's header for a body of LEGS (the quadruped's: footfall phases FR, HL, HR)."""
    short = {"front_left": "FL", "front_right": "FR", "hind_left": "HL", "hind_right": "HR"}
    others = ", ".join(short.get(leg, leg) for leg in legs[1:])
    pairs = " / ".join(p for p in pair_names(legs) if p)
    per_pair = f" {pairs}" if pairs else ""
    return [f"| run | fitness (ul, 2000 steps) | {steps} steps: distance (ul) | stop | gait (nearest, distance) | footfall phases {others} (cycles) | "
            f"duty factor | steps per foot | clearance per foot (L) | knee{per_pair} (rad), trunk (L) | hip pitch swing{per_pair} (rad) | "
            "bars failed (feet) | walks |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]


def pair_names(legs):
    """What the report calls each pair of legs: front / hind for four, front / middle / hind for six,
    nothing for two (a biped's one pair)."""
    return {4: ("front", "hind"), 6: ("front", "middle", "hind")}.get(len(legs), ("",) * (len(legs) // 2))


def joint_column(columns, leg, joint):
    """LEG's JOINT angle column: LEG_JOINT (the paper's leg), or the leg's URDF joint whose name holds
    JOINT (a leg of other than three joints: "left_knee_joint"); None when the leg has none."""
    if f"{leg}_{joint}" in columns:
        return columns[f"{leg}_{joint}"]
    for name, values in columns.items():
        if name.startswith(f"{leg}_") and joint in name and not name.endswith(("_vel", "_motor", "_target")):
            return values
    return None


def posture_text(columns, legs):
    """Mean knee angle of each pair (front / hind for four legs), and trunk height / its standing
    height, over the second half."""
    half = len(columns["step"]) // 2

    def mean(values):
        return sum(values) / len(values)

    knees = []
    for first in range(0, len(legs), 2):
        angles = [joint_column(columns, leg, "knee") for leg in legs[first:first + 2]]
        knees.append("-" if None in angles else f"{mean([v for a in angles for v in a[half:]]):.2f}")
    trunk = mean(columns["waist_height"][half:]) / columns["waist_height"][0]
    return f"{' / '.join(knees)}, {trunk:.2f}"


def swing_text(columns, legs):
    """Each pair's hip pitch swing over the second half: half its range, the smaller of the pair's two
    legs (the biped's posture measure, criterion_v2's hip_pitch_swing_rad), front / hind for four legs."""
    half = len(columns["step"]) // 2
    swings = []
    for first in range(0, len(legs), 2):
        pitches = [joint_column(columns, leg, "hip_pitch") for leg in legs[first:first + 2]]
        swings.append("-" if None in pitches else f"{gait.least_swing([p[half:] for p in pitches]):.2f}")
    return " / ".join(swings)


def failed_text(failed):
    """The bars a walk fails, each with the number of feet failing it: "clearance_L (4), completed"."""
    counts = {}
    for f in failed:
        bar = f.split(": ", 1)[-1]
        counts[bar] = counts.get(bar, 0) + 1
    return ", ".join(f"{bar} ({n})" if any(": " in f and f.endswith(bar) for f in failed) else bar
                     for bar, n in counts.items()) or "none"


def markers(steps):
    """The BEGIN and END markers of a page's block for the report over STEPS (a page may hold one
    block per judged length: `<!-- quadruped.py report --steps 20000: begin -->`)."""
    which = "" if steps == JUDGED_STEPS else f" --steps {steps}"
    return f"<!-- quadruped.py report{which}: begin -->", f"<!-- quadruped.py report{which}: end -->"


def write_table(path, table, steps=JUDGED_STEPS):
    """The report's tables into PATH, between the markers of its judged length."""
    BEGIN, END = markers(steps)
    with open(path) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit(f"bipedevo quadruped: {path} has no {BEGIN} ... {END} block")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(path, "w") as f:
        f.write(f"{head}{BEGIN}\n{table}\n{END}{tail}")
    print(f"[quadruped] tables written to {path}")


def figure(walks, path):
    """The footfall diagram (which feet are down) of each controller's best, its last 3 s: the
    farthest of its walks that walk, or the farthest walk when none does."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    best = {}
    for d, (result, limbs, columns) in walks.items():
        controller = d.rsplit("-seed", 1)[0]
        rank = (limbs["walks"], result["fitness"])
        if controller not in best or rank > (best[controller][2]["walks"], best[controller][1]["fitness"]):
            best[controller] = (d, result, limbs, columns)
    fig, axes = plt.subplots(len(best), 1, figsize=(9, 1.6 + 1.1 * len(best)), squeeze=False)
    for ax, (controller, (d, result, limbs, columns)) in zip(axes[:, 0], sorted(best.items())):
        time = columns["time"]
        first = max(0, len(time) - round(3.0 / (time[1] - time[0])))
        for row, (name, down) in enumerate(limbs["down"].items()):
            spans = [(time[a], time[min(b, len(time) - 1)] - time[a]) for a, b in gait.runs_of(down[first:], True)
                     for a, b in [(a + first, b + first)]]
            ax.broken_barh(spans, (row - 0.4, 0.8), color="0.25")
        ax.set_yticks(range(len(limbs["down"])), [n.replace("_", " ") for n in limbs["down"]])
        ax.invert_yaxis()
        ax.set_xlim(time[first], time[-1])
        ax.set_title(f"{d}: {result['fitness']:.2f} ul, nearest gait {limbs['gait']}, duty factor "
                     f"{limbs['duty_factor']:.2f}, {'walks' if limbs['walks'] else 'does not walk'} (stance in black)",
                     fontsize=9)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"[quadruped] figure: {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    r = commands.add_parser("run")
    r.add_argument("--controllers", default=",".join(CONTROLLERS))
    r.add_argument("--seeds", default="1-6")
    r.add_argument("--runs", default=os.path.join(TOP, "runs", "quadruped"))
    r.add_argument("--docs", default=os.path.join(TOP, "data", "studies", "quadruped"))
    r.add_argument("--workers", type=int, default=2)
    r.add_argument("--generations", type=int, default=GENERATIONS)
    r.add_argument("--bin", default="", help="the folder of the master and worker to run (default: the one bipedevo finds, bipedevo.paths)")
    r.add_argument("--body", default=BODY, help="the robot's URDF file (default: docs/bodies/quadruped.urdf)")
    p = commands.add_parser("report")
    p.add_argument("--docs", default=os.path.join(TOP, "data", "studies", "quadruped"))
    p.add_argument("--figure", default="")
    p.add_argument("--write", default="", help="write the tables into this page, between its report markers")
    p.add_argument("--body", default=BODY, help="the robot's URDF file the runs evolved on (default: docs/bodies/quadruped.urdf)")
    p.add_argument("--steps", type=int, default=JUDGED_STEPS,
                   help=f"the length of the judged walk, its second half the steady state (default {JUDGED_STEPS}, the paper's test)")
    args = parser.parse_args()
    args.body = os.path.abspath(args.body)
    if not os.path.isfile(args.body):
        sys.exit(f"bipedevo quadruped: no body file {args.body}")
    if args.command == "report" and args.steps < 1000:
        parser.error(f"--steps must be at least 1000 (a second half of several strides), got {args.steps}")
    return run(args) if args.command == "run" else report(args)

