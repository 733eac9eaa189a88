#!/usr/bin/python3
"""The one results page: what reproduces and what does not, by criterion v2 and the robustness
curve, with the denominators and the held-out seeds, and every study configuration tried, a line
each. Writes docs/reproduction/results.md and puts its summary between the results markers of
docs/REPRODUCTION.md and README.md, so that the three agree by construction; under each heading of
the dated study notes (NOTES), the same figures for every committed study the note names.

    bipedevo results            (write)
    bipedevo results --check    (exit 1, naming the file, if any is not what it would write)

Reads what the other tools wrote: each study's gait.json (python/bipedevo/studies/studies.py, 5000-step re-runs),
data/reproduction/lasting.json and data/studies/heldout/lasting.json (python/bipedevo/studies/lasting.py); each
study's controller, flags and start from its file (studies/files/NAME.toml).
"""
import argparse
import json
import os
import re
import sys

from .. import paths
from . import bars
from . import experiment
from . import gait
from . import lasting
from . import screen
from . import studies as committed_runs

TOP = paths.top()
DOCS = os.path.join(TOP, "data", "reproduction")
HELDOUT = os.path.join(TOP, "data", "studies", "heldout")
PAGES = os.path.join(TOP, "docs", "reproduction")  # the pages about DOCS's runs
PAGE = os.path.join(PAGES, "results.md")
BEGIN, END = experiment.RESULTS_BEGIN, experiment.RESULTS_END
TARGETS = (os.path.join(TOP, "docs", "REPRODUCTION.md"), os.path.join(TOP, "README.md"))
# The headline pipelines and the literal protocol (docs/studies/preregistration-heldout.md).
D = "steps5000-push40worst2resampled-decoupled"
G = "then60-clean1push40worst3resampled-frombest-body-mirrored-global-champion"
OLD_BARS = {"decoupled": (40, 30), "global": (40, 20)}  # the earlier headlines' one-push bars
# The paper's own events (Sec. 5.1, 5.2) and the words each count quotes; ours judged by the same
# events (docs/studies/preregistration-screen.md, "What is judged"), from bipedevo screen events.
EVENTS = os.path.join(TOP, "data", "studies", "paper-events.json")
PAPER_EVENTS = {
    "decoupled": (("E1", "a stable gait cycle in the 2000-step evaluation", '5 of 6 ("five out of six runs evolved stable gait cycles")'),
                  ("E2", "completes the 5000-step run", '3 of the 5 gaits ("two had trajectories which twisted too much and '
                   'therefore were prematurely terminated"; the sixth run is not described)'),
                  ("E3", "terminated by twisting in the 5000-step run", "2 of 6"),
                  ("E4", "completes it walking straight (course within 0.2 rad)",
                   'not stated ("the trajectories often veered off sideways")')),
    "global": (("E1", "a stable gait cycle in the 2000-step evaluation", '6 of 6 ("all of them had evolved stable walking")'),
               ("E2", "completes the 5000-step run", '6 of 6 ("none of the runs had to be prematurely terminated")'),
               ("E3", "terminated by twisting in the 5000-step run", "0 of 6"),
               ("E4", "completes it walking straight (course within 0.2 rad)",
                '"most" of 6 ("most of the trajectories were more or less straight")')),
}


def study_of(name):
    """A study's file (studies/files/NAME.toml); a champion study's is the file of the study it ranks."""
    return lasting.BY_NAME[lasting.CHAMPION_OF.get(name, name)]


def flags_of(name):
    """A study's flags, as its file gives them."""
    return " ".join(study_of(name).flags) or "(the paper's protocol)"


def load_json(path, default):
    if not os.path.exists(path):
        return default
    with open(path) as f:
        return json.load(f)


def records_by_study(path):
    by = {}
    for r in load_json(path, []):
        by.setdefault(r["study"], []).append(r)
    return by


def count(rows, test):
    return f"{sum(1 for r in rows if test(r))} of {len(rows)}"


def long_counts(rows, controller):
    """v1 over 20000 steps with the old one-push bar; v2 over 20000 steps with the curve's 90% level."""
    lateral, frontal = OLD_BARS[controller]
    old = count(rows, lambda r: r["long_v1"] and r["lateral"] >= lateral and r["frontal"] >= frontal)
    new = ("curve not measured" if any(r["curve"] is None for r in rows) else
           count(rows, lambda r: r["long_v2"] and r["curve"]["level_90"] >= lasting.CURVE_BAR))
    return old, new


def posture(rows):
    if not rows:
        return "-"
    knee, waist = gait.mean_posture(r["posture"] for r in rows)
    return f"{knee:.2f} rad / {waist:.2f} L"


def heldout_cell(rows, text, wanted=6):
    if not rows:
        return "not run yet"
    return text(rows) + ("" if len(rows) >= wanted else f" (of the {len(rows)} of {wanted} seeds finished)")


def event_counts(events, protocol, controller, group, event):
    rows = [v for k, v in events.items() if k.split("|")[:3] == [protocol, controller, group]]
    return count(rows, lambda r: r[event]) if rows else None


def literal_rows(selected, heldout):
    """The literal protocol's rows: the paper's events as the paper states them, ours counted by
    the same events, then criteria v1 and v2 over 5000 steps; the mapped MathEngine world in one row."""
    events = load_json(EVENTS, {})
    lines = []
    for controller in ("decoupled", "global"):
        for event, words, paper in PAPER_EVENTS[controller]:
            ours = [event_counts(events, "literal", controller, group, event) or "not judged"
                    for group in ("selected", "heldout")]
            lines.append(f"| {controller}, literal protocol: {event}, {words} | {paper} | {ours[0]} | **{ours[1]}** | - |")
        sel, held = selected.get(controller, []), heldout.get(controller, [])
        sel_text = (f"v1 {count(sel, lambda r: r['test_v1'])}, v2 {count(sel, lambda r: r['test_v2'])}" if sel else "not run")
        lines.append(f"| {controller}, literal protocol: walks by v1 / v2 over 5000 steps | - | {sel_text} | "
                     + heldout_cell(held, lambda rs: f"v1 {count(rs, lambda r: r['test_v1'])}, "
                                                     f"**v2 {count(rs, lambda r: r['test_v2'])}**")
                     + f" | {posture(held or sel)} |")
        prefix = f"mathengine-{controller}"
        held = heldout.get(prefix, [])
        me = ", ".join(f"{e} {event_counts(events, 'mathengine', controller, 'heldout', e) or '-'}"
                       for e, _, _ in PAPER_EVENTS[controller])
        lines.append(f"| {controller}, literal, MathEngine's defaults: E1-E4; v1 / v2 over 5000 steps | - | not run | "
                     + heldout_cell(held, lambda rs: f"{me}; v1 {count(rs, lambda r: r['test_v1'])}, "
                                                     f"**v2 {count(rs, lambda r: r['test_v2'])}**")
                     + f" | {posture(held)} |")
    return lines


def headline_rows(selected, heldout):
    lines = []
    for controller, prefix in (("decoupled", D), ("global", G)):
        sel, held = selected.get(prefix, []), heldout.get(prefix, [])
        old, new = long_counts(sel, controller)
        lateral, frontal = OLD_BARS[controller]
        lines.append(
            f"| {controller} headline pipeline ({prefix}): walks over 20000 steps and withstands pushes | not tested | "
            f"v1 + one push {lateral} / {frontal}: {old}; v2 + curve >= {lasting.CURVE_BAR:g}: {new} | "
            + heldout_cell(held, lambda rs: "pre-registered bar (v2 + curve >= "
                                            f"{lasting.CURVE_BAR:g}): **{long_counts(rs, controller)[1]}**; "
                                            f"v1 + one push: {long_counts(rs, controller)[0]}")
            + f" | {posture(held or sel)} |")
    return lines


def denominators(studies):
    evolved = [s for s in studies if not s.endswith("-champion")]
    judged = [(c, s) for c, s, _, _ in lasting.STUDIES if s in studies and not s.endswith("-champion")]
    decoupled = sum(1 for c, _ in judged if c == "decoupled")
    glob = sum(1 for c, _ in judged if c == "global")
    seeds = sum(len(r) for r in studies.values())
    return (f"Denominators: data/reproduction/ holds {len(studies)} study configurations ({len(evolved)} evolved, "
            f"{len(studies) - len(evolved)} champion re-rankings of evolved runs) in {seeds} seed folders, every one "
            f"tried before the held-out runs; the decoupled headline was chosen among the {decoupled} decoupled and "
            f"the global one among the {glob} global configurations that python/bipedevo/studies/lasting.py judges, after seeing "
            "their results on seeds 1-6. Only the held-out column was judged by a bar fixed before its runs.")


def summary(studies, selected, heldout):
    """The first screen: the claims, the paper's figures, ours on the selected and the held-out seeds."""
    return ["**What reproduces and what does not.** Criterion v2 (docs/MODEL.md, \"Is it walking? Criterion v2\") "
            "was written down before it was applied; the robustness curve pushes every part of the stride "
            "(\"Robustness over the gait cycle\"); the held-out seeds 101-106 and their bar were committed in "
            "docs/studies/preregistration-heldout.md before their runs. v1 is the earlier criterion, beside it. "
            "The paper's claims are its own events (E1-E4, defined in docs/studies/preregistration-screen.md before "
            "they judged these runs: E1 is criterion v1 on the best's own 2000-step walk, with 4 landings a foot), its "
            "column quoting its words.", "",
            "| claim | paper | ours, seeds 1-6 | ours, held-out seeds 101-106 | knee / waist height |",
            "|---|---|---|---|---|"] + literal_rows(selected, heldout) + headline_rows(selected, heldout) + [
            "", denominators(studies), "", clearance_line(studies), long_v2_line(selected), bars_line(), screen_line(),
            "The per-study counts: "
            "[results.md](reproduction/results.md), [studies.md](reproduction/studies.md), "
            "[lasting.md](reproduction/lasting.md)."]


def bars_line():
    """What stepping over bars says of the committed walkers' clearance (python/bipedevo/studies/bars.py)."""
    rows = load_json(os.path.join(TOP, "data", "studies", "bars", "bars.json"), [])
    if not rows:
        return "Clearance by bars: not run."
    return ("Clearance by bars (docs/MODEL.md, \"Bars across the path\"; the headline walkers and the maps' v2 "
            "walkers over bars across the path): " + bars.summary(rows) + " [bars.md](reproduction/../studies/bars.md).")


def screen_line():
    """What the pre-registered screen of the literal protocol's factors found (python/bipedevo/studies/screen.py)."""
    judged = load_json(os.path.join(TOP, "data", "studies", "screen", "screen.json"), {})
    counts = judged.get("levels", {})
    if not counts or not all(level in counts for level in screen.LEVELS):
        return "The screen of the literal protocol's factors: not complete."
    return ("The screen of the literal protocol's factors (docs/studies/preregistration-screen.md, on seeds 201-206): "
            + screen.summary(counts) + " [screen.md](reproduction/../studies/screen.md).")


def long_v2_line(selected):
    """The bests that walk by v2 over LONG_STEPS, by study and seed, with their knee angle and curve level."""
    rows = [r for rows in selected.values() for r in rows]
    passing = [r for r in rows if r["long_v2"]]
    if not passing:
        return f"None of the {len(rows)} bests lasting.py judges walks by v2 over {lasting.LONG_STEPS} steps."
    names = "; ".join(f"{r['study']} seed {r['seed']} (knee {r['posture']['mean_knee_rad']:.2f} rad"
                      + (f", curve {r['curve']['level_90']:g}" if r["curve"] else "") + ")" for r in passing)
    return (f"Over {lasting.LONG_STEPS} steps, judged on the longer walk's second half, {len(passing)} of the "
            f"{len(rows)} bests lasting.py judges walk by v2: {names}.")


def clearance_line(studies):
    """How many committed bests pass v2 in their 5000-step re-run, and how high the v1 walkers lift their feet."""
    gaits = [load_json(os.path.join(folder, "gait.json"), {}).get("gait") for runs in studies.values()
             for _, folder in runs]
    gaits = [g for g in gaits if g and "v2" in g]
    walkers = [g for g in gaits if g["walks_stably"]]
    only = sum(1 for g in walkers if g["v2"]["failed"] == ["clearance_L"])
    lifts = sorted(g["v2"]["values"]["clearance_L"] for g in walkers if g["v2"]["values"]["clearance_L"] is not None)
    text = (f"{sum(g['walks_v2'] for g in gaits)} of the {len(gaits)} committed bests walk by criterion v2 in their "
            f"5000-step re-run; of the {len(walkers)} that walk by v1, {only} miss only v2's foot clearance")
    if lifts:
        text += (f": their feet rise {100 * lifts[0]:.1f}-{100 * lifts[-1]:.1f}% of a leg length at the peak of a "
                 f"swing (median {100 * lifts[len(lifts) // 2]:.1f}%), where v2 asks {100 * gait.MIN_CLEARANCE_L:g}%")
    return text + "."


def study_figures(runs, rows):
    """(v1 / v2 at 5000 steps, v1 / v2 over 20000 steps, median curve level) of a study's committed
    RUNS and its lasting.py ROWS, as the configuration table gives them."""
    gaits = [load_json(os.path.join(folder, "gait.json"), {}).get("gait") for _, folder in runs]
    at5000 = (f"{sum(bool(g and g['walks_stably']) for g in gaits)} / {sum(bool(g and g.get('walks_v2')) for g in gaits)}")
    long = f"{sum(r['long_v1'] for r in rows)} / {sum(r['long_v2'] for r in rows)}" if rows else "-"
    levels = sorted(r["curve"]["level_90"] for r in rows if r["curve"] is not None)
    return at5000, long, f"{levels[len(levels) // 2]:g}" if levels else "-"


def configuration_table(studies, by_study):
    lines = ["| study | controller | flags | seeds | v1 / v2 at 5000 steps | v1 / v2 over 20000 steps | "
             "curve 90% level (median) |", "|---|---|---|---|---|---|---|"]
    for study, runs in sorted(studies.items()):
        at5000, long, level = study_figures(runs, by_study.get(study, []))
        start = study_of(study).start_study
        start = f" (generation 0 from {start}-seedN)" if start else ""
        lines.append(f"| {study} | {study_of(study).controller} | `{flags_of(study)}`{start} | "
                     f"{lasting.seeds_text([seed for seed, _ in runs])} | {at5000} | {long} | {level} |")
    return lines


# Dated notes: under the title and each "## " heading of these, the configuration table's figures
# for every committed study the section names, so that a note's count of the time stands beside the
# measurement of now.
NOTES = (os.path.join(TOP, "docs", "studies", "lasting-walkers.md"),
         os.path.join(TOP, "docs", "studies", "2026-12-19-reproduction-studies.md"))
NOTE_BEGIN, NOTE_END = "<!-- table:begin (python/bipedevo/studies/results.py) -->", "<!-- table:end -->"
# A study named in prose: a hyphenated token (a folder's name, with or without -seedN), so that the
# plain words "decoupled" and "global" are not taken for the literal-protocol studies.
STUDY_TOKEN = re.compile(r"(?<![\w.-])([a-z0-9][a-z0-9.]*(?:-[a-z0-9.]+)+[A-Z]?)")
BRACES = re.compile(r"([\w.-]*)\{([\w.,-]+)\}([\w.-]*)")  # a shell's steps5000-{decoupled,global}-seedN


def named_studies(text, studies):
    """The committed studies TEXT names, in the order it first names them."""
    text = BRACES.sub(lambda m: " ".join(m[1] + choice + m[3] for choice in m[2].split(",")), text)
    found = []
    for token in STUDY_TOKEN.findall(text):
        name = re.sub(r"-seed(?:\d+|[A-Z])$", "", token.rstrip("."))
        if name in studies and name not in found:
            found.append(name)
    return found


def note_block(names, studies, by_study):
    if not names:
        return []
    cells = []
    for name in names:
        at5000, long, level = study_figures(studies[name], by_study.get(name, []))
        seeds = [seed for seed, _ in studies[name]]
        cells.append(f"{name} (seed{'s' if len(seeds) > 1 else ''} {lasting.seeds_text(seeds)}): {at5000}; {long}; {level}")
    return [NOTE_BEGIN, "*The tables now ([every configuration tried](../reproduction/results.md); v1 / v2 at 5000 "
            "steps; v1 / v2 over 20000 steps; the curve's median 90% level): " + "; ".join(cells) + ".*", NOTE_END]


def with_note_blocks(text, studies, by_study):
    """TEXT with the generated block under its title and under each section's heading."""
    text = re.sub(r"\n" + re.escape(NOTE_BEGIN) + r".*?" + re.escape(NOTE_END) + r"\n", "\n", text, flags=re.S)
    out = []
    for section in re.split(r"(?m)^(?=## )", text):
        heading, _, body = section.partition("\n")
        block = note_block(named_studies(body, studies), studies, by_study)
        out.append("\n".join([heading, *block]) + "\n" + body if block else section)
    return "".join(out)


def render():
    """{path: text} of the page and of each target with its block replaced."""
    studies = committed_runs.committed(DOCS)
    selected = records_by_study(os.path.join(DOCS, "lasting.json"))
    heldout = records_by_study(os.path.join(HELDOUT, "lasting.json"))
    head = summary(studies, selected, heldout)
    page = ["# Results, in one place", "", "Generated by `bipedevo results`; do not edit by hand.",
            "", *[line.replace("](reproduction/", "](") for line in head], "",
            "## Every study configuration tried", "",
            f"{len(studies)} configurations, a line each: the flags beyond `--controller` and `--seed` (300 "
            "generations of the paper's GA unless they say otherwise), the seeds committed, how many of their bests "
            "walk by criterion v1 / v2 in the 5000-step re-run (python/bipedevo/studies/studies.py) and over 20000 steps "
            "(python/bipedevo/studies/lasting.py), and the median 90% level of the robustness curve where measured. Held-out runs: "
            "[docs/studies/heldout.md](../studies/heldout.md).", "",
            *configuration_table(studies, selected)]
    out = {PAGE: "\n".join(page) + "\n"}
    for note in NOTES:
        with open(note) as f:
            out[note] = with_note_blocks(f.read(), studies, selected)
    block = "\n".join([BEGIN, *head, END])
    for target in TARGETS:
        with open(target) as f:
            text = f.read()
        if BEGIN not in text or END not in text:
            raise ValueError(f"{os.path.relpath(target, TOP)} has no results markers ({BEGIN} ... {END})")
        start, end = text.index(BEGIN), text.index(END) + len(END)
        out[target] = text[:start] + block.replace("](reproduction/", "](" + os.path.relpath(
            PAGES, os.path.dirname(target)) + "/") + text[end:]
    return out


SEED_COUNT = re.compile(r"\b\d+ of (?:6|12|18|24|36|38|48)\b")
# A block a tool writes into a page: <!-- NAME:begin ... --> ... <!-- NAME:end --> (or ": begin").
GENERATED_BLOCK = re.compile(r"<!--[^>]*?\bbegin\b[^>]*-->.*?<!--[^>]*?\bend\b[^>]*-->", re.S)


def page_kind(path, text):
    """Why a page under docs/ may hold seed counts outside generated blocks, or "" if it may not:
    "pre-registration" (frozen before its runs), "generated" (written whole by a tool and checked
    against its data), "dated note" (what was seen on a date, named as such in its opening, with
    the counts of now in a block above it where its runs are committed)."""
    name, head = os.path.basename(path), text[:700]
    if name.startswith("preregistration-"):
        return "pre-registration"
    if head.startswith("Generated by `") or "\nGenerated by `" in head or "<!-- generated by" in head:
        return "generated"
    if re.match(r"\d{4}-\d{2}-\d{2}-", name) or "A dated note" in head or path in NOTES:
        return "dated note"
    return ""


def stray_counts(top=TOP):
    """Seed counts ("4 of 6") written by hand in README.md or in any page under docs/ of the
    checkout TOP, outside the blocks a tool writes: a finding gives its count through a generated
    block or table, so that no two pages disagree (page_kind says which pages are exempt, and why)."""
    found = []
    pages = [os.path.join(top, "README.md")]
    for folder, _, names in os.walk(os.path.join(top, "docs")):
        pages += [os.path.join(folder, n) for n in sorted(names) if n.endswith(".md")]
    for path in pages:
        with open(path) as f:
            text = f.read()
        if page_kind(path, text):
            continue
        text = GENERATED_BLOCK.sub("", text)
        found += [f"{os.path.relpath(path, top)}: \"{m.group(0)}\"" for m in SEED_COUNT.finditer(text)]
    return found


LIMITATIONS_LINES = 12


def long_limitations():
    """README's "Known limitations" past LIMITATIONS_LINES lines: the detail belongs on the pages it
    links to (docs/LIMITATIONS.md, the results page)."""
    with open(os.path.join(TOP, "README.md")) as f:
        text = f.read()
    section = re.search(r"^## Known limitations\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    if section is None:
        return "README.md has no \"## Known limitations\" section"
    lines = [line for line in section.group(1).splitlines() if line.strip()]
    if len(lines) > LIMITATIONS_LINES:
        return f"README.md's Known limitations has {len(lines)} lines (at most {LIMITATIONS_LINES}: link to docs/LIMITATIONS.md)"
    return ""


def write_all(check=False):
    """Writes the page and the blocks (with CHECK, nothing: 1 if any differs); 2 on bad input."""
    try:
        files = render()
    except (OSError, ValueError) as error:
        print(f"bipedevo results: {error}", file=sys.stderr)
        return 2
    stale = []
    for path, text in files.items():
        current = open(path).read() if os.path.exists(path) else None
        if current != text:
            stale.append(os.path.relpath(path, TOP))
            if not check:
                with open(path, "w") as f:
                    f.write(text)
    strays = stray_counts()
    if strays:
        print(f"bipedevo results: seed counts written by hand (give them through the results page): {'; '.join(strays)}",
              file=sys.stderr)
        return 1
    too_long = long_limitations()
    if too_long:
        print(f"bipedevo results: {too_long}", file=sys.stderr)
        return 1
    if check and stale:
        print(f"bipedevo results: not what the data gives: {', '.join(stale)} (run bipedevo results)",
              file=sys.stderr)
        return 1
    return 0


def main_write():
    return write_all(check=False)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a file differs")
    return write_all(parser.parse_args().check)

