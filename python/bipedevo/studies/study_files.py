"""The study files: one TOML file per study under studies/files/ (NAME.toml), read and checked.

A study file says what a study is, not what it found:

    controller = "decoupled"                 # the master's --controller
    label = "5000-step selection"            # the report's words for it
    flags = ["--steps", "5000"]              # the master's flags beyond --controller and --seed
    seeds = "1-6"                            # the seeds committed under data/reproduction/NAME-seedN/
    lasting = true                           # judged by python/bipedevo/studies/lasting.py's report (else by studies.py only)
    order = 1                                # the report's column order (studies without it come last)
    reference = "steps5000-decoupled"        # the noiseless study whose pushes are its push bar
    champion = true                          # also the study NAME-champion: each run's champion (champion.py)
    curve = true                             # its bests pushed over the gait cycle in the report
    champion_curve = true                    # the champion study's too
    [task]                                   # the task (docs/MODEL.md, "The task"), as model settings:
    terrain = "slope"                        #   each key a setting, passed as its flag (--terrain slope);
    slope_deg = 5.0                          #   the master and the workers check them and name a wrong one
    [start]                                  # generation 0 from another study's seed N:
    from = "best"                            #   its committed best ("best") or its run's last population
    study = "steps5000-push40x1resampled-body-mirrored-global"   # ("last-population")

A new study is a new file. Errors name the file and the key.
"""
from __future__ import annotations

import dataclasses
import os
import tomllib

from .. import controllers, paths

FILES = paths.in_checkout("studies", "files")
STARTS = ("best", "last-population")
LAST = 1_000_000  # the order of a study that gives none


@dataclasses.dataclass(frozen=True)
class Study:
    name: str
    controller: str
    label: str
    flags: tuple
    seeds: tuple
    lasting: bool
    order: int = LAST
    reference: str = ""
    champion: bool = False
    curve: bool = False
    champion_curve: bool = False
    start_from: str = ""
    start_study: str = ""


# key: (type, required)
KEYS = {"controller": (str, True), "label": (str, True), "flags": (list, True), "seeds": (str, True),
        "lasting": (bool, True), "order": (int, False), "reference": (str, False), "champion": (bool, False),
        "curve": (bool, False), "champion_curve": (bool, False), "start": (dict, False), "task": (dict, False)}


def task_flags(task: dict, where: str) -> list[str]:
    """A [task] table as the master's flags: key k = v is --k-with-dashes v (booleans true/false);
    ValueError naming the file and the key for a value that is not a string, number or boolean."""
    flags = []
    for key, value in task.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (int, float, str)):
            text = repr(value) if isinstance(value, float) else str(value)
        else:
            raise ValueError(f"{where}: [task] {key} must be a string, number or boolean, got {value!r}")
        flags += ["--" + key.replace("_", "-"), text]
    return flags


def parse_seeds(text: str, allow_none: bool = False) -> list[int]:
    """"1-6" or "1,3,5": the seeds, in order; "" is none only if ALLOW_NONE (a study file's seeds,
    not a command line's); ValueError naming the bad part for anything else."""
    if not text and allow_none:
        return []
    seeds = []
    for part in text.split(","):
        low, dash, high = part.partition("-")
        try:
            first, last = int(low), int(high if dash else low)
        except ValueError:
            raise ValueError(f"bad seed range {part!r}") from None
        if first < 1 or last < first:
            raise ValueError(f"bad seed range {part!r}")
        seeds += range(first, last + 1)
    return seeds


def _checked(path, data):
    """The file's keys, each of its type, the required ones present; ValueError naming the file and key."""
    where = os.path.basename(path)
    for key in data:
        if key not in KEYS:
            raise ValueError(f"{where}: unknown key {key!r} (the keys: {', '.join(KEYS)})")
    for key, (kind, required) in KEYS.items():
        if required and key not in data:
            raise ValueError(f"{where}: missing {key!r}")
        if key in data and not isinstance(data[key], kind):
            raise ValueError(f"{where}: {key!r} must be a {kind.__name__}, got {data[key]!r}")
    controllers.check(data["controller"], where)
    if not all(isinstance(flag, str) for flag in data["flags"]):
        raise ValueError(f"{where}: 'flags' must be a list of strings")
    start = data.get("start", {})
    if start and (set(start) != {"from", "study"} or start["from"] not in STARTS):
        raise ValueError(f"{where}: [start] needs from = {' or '.join(repr(s) for s in STARTS)} and study = \"NAME\"")
    try:
        seeds = parse_seeds(data["seeds"], allow_none=True)
    except ValueError as error:
        raise ValueError(f"{where}: seeds: {error}") from None
    return data, start, seeds, task_flags(data.get("task", {}), where)


def load(path: str) -> Study:
    """One study file; ValueError naming the file and what is wrong."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{os.path.basename(path)}: not TOML: {error}") from None
    data, start, seeds, task = _checked(path, data)
    return Study(name=os.path.basename(path)[:-len(".toml")], controller=data["controller"], label=data["label"],
                 flags=tuple(data["flags"]) + tuple(task), seeds=tuple(seeds), lasting=data["lasting"],
                 order=data.get("order", LAST), reference=data.get("reference", ""),
                 champion=data.get("champion", False), curve=data.get("curve", False),
                 champion_curve=data.get("champion_curve", False),
                 start_from=start.get("from", ""), start_study=start.get("study", ""))


def load_all(folder: str = FILES) -> list[Study]:
    """Every study file of FOLDER, in the report's order; the studies they name must exist. Outside a
    checkout the default FOLDER holds none (the commands that need them say so, bipedevo.cli)."""
    if folder == FILES and not os.path.isdir(folder):
        return []
    studies = [load(os.path.join(folder, name)) for name in sorted(os.listdir(folder)) if name.endswith(".toml")]
    names = {s.name for s in studies}
    for s in studies:
        for key, other in (("[start] study", s.start_study), ("reference", s.reference)):
            if other and other not in names:
                raise ValueError(f"{s.name}.toml: {key} {other!r} has no study file")
    return sorted(studies, key=lambda s: (s.order, s.name))
