#!/usr/bin/python3
"""The pre-registered screen of the literal protocol's factors (docs/studies/preregistration-screen.md).

    bipedevo screen population RUN/checkpoint.json    the last population's diversity (JSON)
    bipedevo screen report [--data data/studies/screen] [--out FILE.md]
    bipedevo screen events [--out data/studies/paper-events.json]   the literal runs by the same events

`report` judges every committed seed by the plan's events (E1 a gait in the 2000-step walk it was
selected on, E2 completes 5000 steps, E3 twisted in them, E4 walks straight), criteria v1 and v2
on the 5000-step re-run and the posture, checks that each best re-evaluates to its recorded
fitness bit for bit, and applies the plan's bar to each level. It writes DATA/screen.json and
the table (to --out, or stdout).
"""
import argparse
import glob
import json
import math
import os
import re
import sys
import tempfile

from . import gait
from . import rerun

DATA = os.path.join(rerun.TOP, "data", "studies", "screen")
PAGE = os.path.join(rerun.TOP, "docs", "studies", "screen.md")
# The literal protocol's committed runs judged by the same events (issue 48, item 1): the paper's
# protocol on the selected seeds 1-6 and the held-out 101-106, and the held-out runs in the mapped
# MathEngine world. Written by `screen.py events`, read by python/bipedevo/studies/results.py.
EVENTS = os.path.join(rerun.TOP, "data", "studies", "paper-events.json")
LITERAL_RUNS = {
    "literal": (("data/reproduction", "{c}-seed{s}", range(1, 7)), ("data/studies/heldout", "{c}-seed{s}", range(101, 107))),
    "mathengine": (("data/studies/heldout", "mathengine-{c}-seed{s}", range(101, 107)),),
}
# The plan's levels, in its order, and each level's factor (the combination rule picks per factor).
LEVELS = ("literal", "torque75", "torque20", "dt0.006", "dt0.008", "dt0.01", "kneelock0.1", "kneelock0.3",
          "gain1.5", "gain6", "mutations3.5", "mutations14", "combination")
FACTORS = {"torque": ("torque75", "torque20"), "dt": ("dt0.006", "dt0.008", "dt0.01"),
           "kneelock": ("kneelock0.1", "kneelock0.3"), "gain": ("gain1.5", "gain6"),
           "mutations": ("mutations3.5", "mutations14")}
# Ties in the combination rule go to the level nearer the literal value: FACTORS lists them nearest first
# except gain and mutations, whose two levels are equally far (a factor of 2); there the lower one.
CONTROLLERS = ("decoupled", "global")
SEEDS = (201, 202, 203, 204, 205, 206)
EVALUATION_STEPS = 2000
TEST_STEPS = 5000
# E1: criterion v1's tests on the 2000-step walk, with this many landings per foot in its second half.
E1_FOOTFALLS_PER_FOOT = 4
# E4: the waist's course, start to end, within this of the initial sagittal direction.
E4_COURSE_RAD = 0.2
# The paper's column (Sec. 5.1, 5.2), as its text gives it.
PAPER = {
    "decoupled": {"E1": "5 of 6", "E2": "3 of the 5 gaits (the sixth not described)", "E3": "2 of 6",
                  "E4": "not stated ('often veered off sideways')"},
    "global": {"E1": "6 of 6", "E2": "6 of 6", "E3": "0 of 6", "E4": "'most' of 6"},
}


def load_json(path):
    with open(path) as f:
        return json.load(f)


def population(checkpoint):
    """Distinct genotypes of the last population and of its kept 100, and the mean RMS gene distance
    between pairs of the kept 100 (the dashboard's diversity measure)."""
    with open(checkpoint) as f:
        state = json.load(f)
    # The checkpoint is {"body": the run's state as JSON text, "checksum": ...}.
    people = json.loads(state["body"])["population"]
    scored = sorted((p for p in people if "fitness" in p), key=lambda p: -p["fitness"])
    kept = [tuple(p["genes"]) for p in scored[:100]]
    pairs = [(a, b) for i, a in enumerate(kept) for b in kept[i + 1:]]
    distance = sum(math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)) for a, b in pairs) / len(pairs) if pairs else 0.0
    return {"population": len(people), "distinct": len({tuple(p["genes"]) for p in people}),
            "kept_distinct": len(set(kept)), "kept_mean_rms_distance": round(distance, 6)}


def e1_gait(analysis):
    """E1 (the plan): v1's tests on the selection walk, 4 landings per foot in the second half."""
    return bool(analysis["completed"]
                and analysis["alternation"] >= gait.MIN_ALTERNATION
                and min(analysis["left"]["footfalls_second_half"],
                        analysis["right"]["footfalls_second_half"]) >= E1_FOOTFALLS_PER_FOOT
                and analysis["progress_second_half_ul"] >= gait.MIN_PROGRESS_UL
                and analysis["cycle_spread_rad"] is not None
                and analysis["cycle_spread_rad"] <= gait.MAX_CYCLE_SPREAD)


def course_rad(analysis):
    """The waist's course over the walk, start to end, against the initial sagittal direction."""
    return abs(math.atan2(analysis["lateral_drift_ul"], analysis["distance_ul"]))


def judge(best):
    """Every event and criterion of one committed best."""
    with open(best) as f:
        recorded = json.load(f)
    with tempfile.TemporaryDirectory() as scratch:
        selection = os.path.join(scratch, "2000.csv")
        test = os.path.join(scratch, "5000.csv")
        walk = rerun.paper_test(best, EVALUATION_STEPS, selection)
        result = rerun.paper_test(best, TEST_STEPS, test)
        short = gait.analyse(gait.load(selection), EVALUATION_STEPS)
        long = gait.analyse(gait.load(test), TEST_STEPS)
    if walk["fitness"] != recorded["fitness"]:
        raise SystemExit(f"bipedevo screen: {best} re-evaluates to {walk['fitness']!r}, not its recorded {recorded['fitness']!r}")
    completed = result["stop"] == "completed"
    return {
        "fitness": recorded["fitness"], "test_distance_ul": result["fitness"], "test_stop": result["stop"],
        "test_steps": result["steps"],
        "E1": e1_gait(short), "E2": completed, "E3": result["stop"] == "twisted",
        "E4": completed and course_rad(long) <= E4_COURSE_RAD, "course_rad": course_rad(long),
        "v1": long["walks_stably"], "v2": long["walks_v2"], "v2_failed": long["v2"]["failed"],
        "v2_2000": short["walks_v2"],
        "mean_knee_rad": long["v2"]["posture"]["mean_knee_rad"], "waist_height_L": long["v2"]["posture"]["waist_height_L"],
    }


def fisher_one_sided(a, n, b, m):
    """P(X >= a) for X the first group's successes under the hypergeometric null: a of n against b of m."""
    total, successes = n + m, a + b
    return sum(math.comb(successes, k) * math.comb(total - successes, n - k)
               for k in range(a, min(n, successes) + 1)) / math.comb(total, n)


def levels_of(judged):
    """Per level: its counts per controller and the plan's verdicts."""
    counts = {}
    for level in LEVELS:
        rows = {c: [judged[(level, c, s)] for s in SEEDS if (level, c, s) in judged] for c in CONTROLLERS}
        if not any(rows.values()):
            continue
        counts[level] = {c: {e: sum(1 for r in rows[c] if r[e]) for e in ("E1", "E2", "E3", "E4", "v1", "v2")}
                         | {"runs": len(rows[c])} for c in CONTROLLERS}
    for level, count in counts.items():
        complete = all(count[c]["runs"] == len(SEEDS) for c in CONTROLLERS)
        count["complete"] = complete
        count["reproduces"] = (complete and count["decoupled"]["E1"] >= 4 and count["global"]["E1"] >= 5
                               and count["global"]["E2"] >= 5)
        count["E1_both"] = count["decoupled"]["E1"] + count["global"]["E1"]
        base = counts.get("literal")
        if base and base["complete"] and complete and level != "literal":
            p = fisher_one_sided(count["E1_both"], 12, base["E1_both"], 12)
            count["fisher_p"] = p
            count["improves"] = p < 0.05
    return counts


def combination(counts):
    """The plan's rule: per factor, the level with the most E1 (both controllers) above the literal level's."""
    base = counts.get("literal")
    if not base or not base["complete"]:
        return None
    chosen = {}
    for factor, levels in FACTORS.items():
        if not all(level in counts and counts[level]["complete"] for level in levels):
            return None  # not every level judged yet
        best = max(levels, key=lambda level: (counts[level]["E1_both"], -levels.index(level)))
        if counts[best]["E1_both"] > base["E1_both"]:
            chosen[factor] = best
    return chosen


def committed(data):
    found = {}
    for best in sorted(glob.glob(os.path.join(data, "screen-*-seed*", "best.json"))):
        name = os.path.basename(os.path.dirname(best))
        match = re.fullmatch(r"screen-(.+)-(decoupled|global)-seed(\d+)", name)
        if not match or match[1] not in LEVELS or int(match[3]) not in SEEDS:
            raise SystemExit(f"bipedevo screen: {name} is not a level, controller and seed of the plan")
        found[(match[1], match[2], int(match[3]))] = best
    return found


def table(judged, counts, chosen):
    planned = len(LEVELS) * len(CONTROLLERS) * len(SEEDS)
    done = len(judged) == planned
    lines = ["# The screen of the literal protocol's factors: results" + ("" if done else " so far"), "",
             "<!-- generated by bipedevo screen report; the plan: docs/studies/preregistration-screen.md -->", "",
             f"{len(judged)} of the {len(LEVELS) * len(CONTROLLERS) * len(SEEDS)} planned runs are judged "
             f"({len(counts)} of the {len(LEVELS)} levels begun). Events: E1 a gait in the 2000-step walk "
             "it was selected on, E2 completes the 5000-step run, E3 twisted in it, E4 completes it and walks "
             "straight (course within 0.2 rad). v1 and v2 judge the 5000-step run.", "",
             "| level | controller | runs | E1 gait | E2 completes 5000 | E3 twisted | E4 straight | v1 | v2 | verdict |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for c in CONTROLLERS:
        lines.append(f"| paper | {c} | 6 | {PAPER[c]['E1']} | {PAPER[c]['E2']} | {PAPER[c]['E3']} | {PAPER[c]['E4']} | - | - | - |")
    for level, count in counts.items():
        for c in CONTROLLERS:
            n = count[c]["runs"]
            k = count[c]
            verdict = ""
            if c == "global":
                if not count["complete"]:
                    verdict = "incomplete"
                else:
                    verdict = "reproduces" if count["reproduces"] else "does not reproduce"
                    if "fisher_p" in count:
                        verdict += f"; E1 {count['E1_both']} of 12 against literal, p = {count['fisher_p']:.3f}"
                        verdict += " (improves)" if count["improves"] else ""
            lines.append(f"| {level} | {c} | {n} | {k['E1']} of {n} | {k['E2']} of {n} | {k['E3']} of {n} | "
                         f"{k['E4']} of {n} | {k['v1']} of {n} | {k['v2']} of {n} | {verdict} |")
    lines += ["", "Per run:", "", "| run | fitness | 5000-step stop | distance | E1 | E2 | E3 | E4 | course rad | v1 | v2 (failed) | knee rad | waist L | "
              "distinct of the kept 100 |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    yes = lambda b: "yes" if b else "no"  # noqa: E731
    for (level, c, seed), r in sorted(judged.items(), key=lambda kv: (LEVELS.index(kv[0][0]), kv[0][1], kv[0][2])):
        failed = ", ".join(r["v2_failed"]) if r["v2_failed"] else "-"
        lines.append(f"| {level}-{c}-seed{seed} | {r['fitness']:.3f} | {r['test_stop']} at {r['test_steps']} | "
                     f"{r['test_distance_ul']:.2f} | {yes(r['E1'])} | {yes(r['E2'])} | {yes(r['E3'])} | {yes(r['E4'])} | "
                     f"{r['course_rad']:.2f} | {yes(r['v1'])} | {yes(r['v2'])} ({failed}) | {r['mean_knee_rad']:.2f} | "
                     f"{r['waist_height_L']:.2f} | {'-' if r.get('kept_distinct') is None else r['kept_distinct']} |")
    lines.append("")
    if chosen is None:
        lines.append("The combination: not yet determined (every factor's levels and the literal level must be judged first).")
    elif not chosen:
        lines.append("The combination: no factor has a level above the literal level's E1 count, so none is run.")
    else:
        lines.append("The combination (the plan's rule): " + ", ".join(f"{f} {lv}" for f, lv in chosen.items()) + ".")
    if done:
        lines += ["", "## What it shows", "", summary(counts)]
    return "\n".join(lines) + "\n"


def summary(counts):
    """The findings of a complete screen, every count from COUNTS, with its denominator of levels."""
    levels = [level for level in counts if level != "literal"]
    reproducing = [level for level in levels if counts[level]["reproduces"]]
    improving = [level for level in levels if counts[level].get("improves")]
    best = max(levels, key=lambda level: counts[level]["E1_both"])
    base = counts["literal"]["E1_both"]
    e2 = {c: max(levels, key=lambda level: counts[level][c]["E2"]) for c in CONTROLLERS}
    v2 = sum(counts[level][c]["v2"] for level in counts for c in CONTROLLERS)
    runs = sum(counts[level][c]["runs"] for level in counts for c in CONTROLLERS)
    return (f"{len(levels)} levels beside the literal one (the planned ones and the combination), each on 6 fresh "
            f"seeds per controller ({runs} runs with the literal level). "
            f"Levels that reproduce the paper by the plan's bar: {len(reproducing)} of {len(levels)}"
            f"{' (' + ', '.join(reproducing) + ')' if reproducing else ''}. "
            f"Levels that improve on the literal protocol's E1 ({base} of 12) by the plan's test: "
            f"{len(improving)} of {len(levels)}{' (' + ', '.join(improving) + ')' if improving else ''}; "
            f"the most E1 is {best}'s {counts[best]['E1_both']} of 12 (p = {counts[best]['fisher_p']:.3f}). "
            f"The most runs completing the 5000-step walk (E2): decoupled {e2['decoupled']} "
            f"{counts[e2['decoupled']]['decoupled']['E2']} of 6, global {e2['global']} "
            f"{counts[e2['global']]['global']['E2']} of 6. Criterion v2 passes {v2} of the {runs} runs. "
            "So no level becomes the model's default, and the plan's second round on seeds 301-306, "
            "which it asks for a level that reproduces, has nothing to test.")


def report(args):
    found = committed(args.data)
    cache_path = os.path.join(args.data, "screen.json")
    cache = {}
    if os.path.exists(cache_path):
        with open(cache_path) as f:
            cache = {tuple(k.split("|")): v for k, v in json.load(f)["runs"].items()}
    judged = {}
    for key, best in found.items():
        name = (key[0], key[1], str(key[2]))
        with open(best) as f:
            digest = json.load(f)["fitness"]
        if name in cache and cache[name].get("fitness") == digest:
            judged[key] = cache[name]
        else:
            print(f"[screen] judging {os.path.relpath(best, rerun.TOP)}", file=sys.stderr, flush=True)
            judged[key] = judge(best)
        diversity = os.path.join(os.path.dirname(best), "population.json")
        judged[key]["kept_distinct"] = load_json(diversity)["kept_distinct"] if os.path.exists(diversity) else None
    counts = levels_of(judged)
    chosen = combination(counts)
    if not args.check:
        with open(cache_path, "w") as f:
            json.dump({"runs": {"|".join(map(str, k)): v for k, v in sorted(judged.items())},
                       "levels": counts, "combination": chosen}, f, indent=1, sort_keys=True)
            f.write("\n")
    return rerun.publish(table(judged, counts, chosen), args.out, PAGE, "screen report", args.check)


def events(args):
    """Judges the literal protocol's committed runs by the plan's events; writes EVENTS."""
    out = {}
    for protocol, sources in LITERAL_RUNS.items():
        for c in CONTROLLERS:
            for folder, pattern, seeds in sources:
                group = "selected" if folder == "data/reproduction" else "heldout"
                for seed in seeds:
                    best = os.path.join(rerun.TOP, folder, pattern.format(c=c, s=seed), "best.json")
                    print(f"[screen] judging {os.path.relpath(best, rerun.TOP)}", file=sys.stderr, flush=True)
                    out[f"{protocol}|{c}|{group}|{seed}"] = judge(best)
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    pop = commands.add_parser("population", help="the last population's diversity, from a run's checkpoint")
    pop.add_argument("checkpoint")
    rep = commands.add_parser("report", help="judge every committed seed and print the table")
    rep.add_argument("--data", default=DATA)
    rep.add_argument("--out", default="", help="write the table here (default: stdout; docs/studies/screen.md is the page)")
    rep.add_argument("--check", action="store_true", help="exit 1 if the page (--out, default docs/studies/screen.md) differs")
    ev = commands.add_parser("events", help="judge the literal protocol's committed runs by the same events")
    ev.add_argument("--out", default=EVENTS)
    args = parser.parse_args()
    if args.command == "events":
        return events(args)
    if args.command == "population":
        json.dump(population(args.checkpoint), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    return report(args)

