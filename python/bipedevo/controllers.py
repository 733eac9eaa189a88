"""The controller kinds a genome can name, as the worker registers them (bipedevo-worker --controllers):
the one list, read from the C++ registry (common/sim/controllers.h), not kept here."""
from __future__ import annotations

import functools
import json
import subprocess

from . import paths


@functools.cache
def kinds() -> tuple[dict, ...]:
    """Every registered kind: {"name", "help", "genes" (on the paper's biped)}, in the registry's order."""
    done = subprocess.run([paths.program("bipedevo-worker"), "--controllers"], check=True, capture_output=True, text=True)
    return tuple(json.loads(done.stdout))


def names() -> tuple[str, ...]:
    return tuple(kind["name"] for kind in kinds())


def genes(name: str) -> int:
    """How many genes a NAME genome has on the paper's biped; ValueError for an unregistered NAME."""
    check(name, "bipedevo")
    return next(kind["genes"] for kind in kinds() if kind["name"] == name)


def check(name: str, where: str) -> None:
    """ValueError naming WHERE and every registered kind when NAME is none of them."""
    if name not in names():
        raise ValueError(f"{where}: controller must be one of {', '.join(names())}, got {name!r}")
