"""`bipedevo COMMAND ...` (or `python -m bipedevo COMMAND ...`): the study commands, one program.

Each command is one module of bipedevo.studies; `bipedevo COMMAND --help` gives its options.
"""
from __future__ import annotations

import importlib
import sys

from . import paths

# Each command: its module under bipedevo.studies, what it does, and what to do after an interruption
# (None: the command is not resumable, an interruption just ends it).
COMMANDS: dict[str, tuple[str, str, str | None]] = {
    "study": ("study", "list, run (resumable) and report the study files under studies/files/", "the same command resumes"),
    "experiment": ("experiment", "the paper's whole experiment through the real master and workers", "run the same command again to resume"),
    "results": ("results", "the one results page (README, docs/REPRODUCTION.md) from the committed runs", None),
    "studies": ("studies", "every committed run re-measured, one table per study", None),
    "lasting": ("lasting", "the lasting walkers: bests, 5000-step departures, robustness", "the same command resumes"),
    "screen": ("screen", "the pre-registered screen of the literal protocol's factors", "run it again"),
    "bars": ("bars", "clearance measured by stepping over bars", "run it again"),
    "kinds": ("kinds", "controller kinds (the Matsuoka oscillators) beside the paper's network", "run it again"),
    "islands": ("islands", "four islands against one population at the paper's budget (pre-registered)", "run it again"),
    "maps": ("maps", "MAP-Elites maps of gaits for each controller", "the same command resumes"),
    "quadruped": ("quadruped", "per-limb decoupling on a quadruped", None),
    "algorithms": ("algorithms", "other optimizers (DEAP's CMA-ES and GA) beside the paper's GA", None),
    "archive": ("archive", "a MAP-Elites archive as a table and heat maps", None),
    "champion": ("champion", "a run's champion by post-evaluation", None),
    "gait": ("gait", "gait analysis of a trace (criteria v1 and v2, descriptors)", None),
    "figures": ("figures", "the paper's figures from bipedevo's outputs", None),
    "plot": ("plot", "a run folder's fitness and stop reasons as a PNG", None),
    "robustness-curve": ("robustness_curve", "robustness over the gait cycle", None),
    "selection-cost": ("selection_cost", "where a run's simulation time goes", None),
}

# The commands that read or write a checkout's committed runs, study files or pages.
NEED_CHECKOUT = {"study", "experiment", "results", "studies", "lasting", "screen", "bars", "kinds", "islands", "maps",
                 "quadruped", "algorithms"}


def usage() -> str:
    width = max(len(name) for name in COMMANDS)
    lines = ["usage: bipedevo COMMAND [options]   (bipedevo COMMAND --help for its options)", "", "commands:"]
    lines += [f"  {name:<{width}}  {text}" for name, (_, text, _) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"bipedevo: no command '{name}'\n\n{usage()}", file=sys.stderr)
        return 2
    module_name, _, resume_hint = COMMANDS[name]
    if name in NEED_CHECKOUT:
        try:
            paths.checkout()
        except paths.NotFound as error:
            print(f"bipedevo {name}: {error}", file=sys.stderr)
            return 2
    module = importlib.import_module(f".studies.{module_name}", __package__)
    sys.argv = [f"bipedevo {name}", *rest]
    from .studies import rerun
    try:
        return rerun.run_main(module.main, f"bipedevo {name}", resume_hint)
    except paths.NotFound as error:
        print(f"bipedevo {name}: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (`| head`): nothing left to say
        sys.stderr.close()
        return 0
