"""Re-running a genome file the way the reports do: the paper's test (bipedevo-worker --eval with
evaluation noise off, its other recorded settings kept) and the robustness test
(bipedevo-robustness, a push halfway). Shared by experiment.py, studies.py and lasting.py."""
from __future__ import annotations

import contextlib
import json
from collections.abc import Callable, Iterator, Sequence
from typing import Any
import os
import signal
import subprocess
import sys

from .. import paths
from . import gait

TOP = paths.top()
# The committed runs live under data/, the pages about them under docs/ at the same path.
DATA = os.path.join(TOP, "data")


def pages_of(data: str) -> str:
    """Where the pages about the runs under DATA go: the committed runs live under data/, their pages
    under docs/ at the same path (data/reproduction -> docs/reproduction); any other folder holds both."""
    real = os.path.realpath(data)
    if real.startswith(os.path.realpath(DATA) + os.sep):
        return os.path.join(TOP, "docs", os.path.relpath(real, os.path.realpath(DATA)))
    return data


def paper_test(genome: str, steps: int, trace: str | None = None, flags: Sequence[str] = ()) -> dict[str, Any]:
    """The worker's result (fitness, steps, stop) of `steps` steps; the trace written to `trace` if given.
    FLAGS: further model flags for the walk (bars across the path, say)."""
    command = [paths.program("bipedevo-worker"), "--eval", genome, "--steps", str(steps)] + (["--trace", trace] if trace else [])
    return json.loads(subprocess.run(command + gait.PAPER_TEST_FLAGS + list(flags), check=True, capture_output=True,
                                     text=True).stdout)


def robustness(genome: str, steps: int) -> dict[str, Any]:
    """bipedevo-robustness's report: pushes at half of `steps`, both directions, and frictions."""
    return json.loads(subprocess.run([paths.program("bipedevo-robustness"), "--eval", genome, "--steps", str(steps), "--push-step",
                                      str(steps // 2)], check=True, capture_output=True, text=True).stdout)


@contextlib.contextmanager
def workers(endpoint: str, count: int) -> Iterator[list[subprocess.Popen]]:
    """COUNT bipedevo-worker processes connected to ENDPOINT, stopped (by pid) on leaving, whatever
    the outcome."""
    pool: list[subprocess.Popen] = []
    try:
        for _ in range(count):
            pool.append(subprocess.Popen([paths.program("bipedevo-worker"), "--connect", endpoint, "--log-level", "warn"]))
        yield pool
    finally:
        for w in pool:
            w.terminate()
        for w in pool:
            w.wait()


def _interrupted(signum, frame):
    raise KeyboardInterrupt


def run_main(main: Callable[[], int | None], name: str, resume_hint: str | None = None) -> int:
    """Runs a study command's MAIN and returns its exit code: `kill` counts as Ctrl-C (a master then
    ends its generation), a failed program is named, an interruption says RESUME_HINT if given."""
    signal.signal(signal.SIGTERM, _interrupted)
    try:
        return main() or 0
    except subprocess.CalledProcessError as error:
        print(f"{name}: {' '.join(error.cmd)} failed with exit code {error.returncode}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{name}: interrupted" + (f"; {resume_hint}" if resume_hint else ""), file=sys.stderr)
        return 130


def publish(text: str, out: str | None, page: str, command: str, check: bool) -> int:
    """A generated page: with CHECK, 0 if OUT (default PAGE) holds TEXT, else 1 saying which
    COMMAND (e.g. "screen report") rewrites it; without, TEXT written to OUT, or to stdout."""
    if check:
        path = out or page
        with open(path) as f:
            if f.read() != text:
                print(f"bipedevo {command.split()[0]}: {os.path.relpath(path, TOP)} is not what the committed runs give "
                      f"(run bipedevo {command} --out it)", file=sys.stderr)
                return 1
        return 0
    if out:
        with open(out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0
