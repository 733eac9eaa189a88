"""Re-running a genome file the way the reports do: the paper's test (bipedevo-worker --eval with
evaluation noise off, its other recorded settings kept) and the robustness test
(bipedevo-robustness, a push halfway). Shared by experiment.py, studies.py and lasting.py."""
import json
import os
import signal
import subprocess
import sys

import gait

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The build's programs, in one place for every tool.
BUILD = os.path.join(TOP, "build")
MASTER = os.path.join(BUILD, "master", "bipedevo-master")
WORKER = os.path.join(BUILD, "worker", "bipedevo-worker")
ROBUSTNESS = os.path.join(BUILD, "tools", "bipedevo-robustness")
# The committed runs live under data/, the pages about them under docs/ at the same path.
DATA = os.path.join(TOP, "data")


def pages_of(data):
    """Where the pages about the runs under DATA go: the committed runs live under data/, their pages
    under docs/ at the same path (data/reproduction -> docs/reproduction); any other folder holds both."""
    real = os.path.realpath(data)
    if real.startswith(os.path.realpath(DATA) + os.sep):
        return os.path.join(TOP, "docs", os.path.relpath(real, os.path.realpath(DATA)))
    return data


def paper_test(genome, steps, trace=None, flags=()):
    """The worker's result (fitness, steps, stop) of `steps` steps; the trace written to `trace` if given.
    FLAGS: further model flags for the walk (bars across the path, say)."""
    command = [WORKER, "--eval", genome, "--steps", str(steps)] + (["--trace", trace] if trace else [])
    return json.loads(subprocess.run(command + gait.PAPER_TEST_FLAGS + list(flags), check=True, capture_output=True,
                                     text=True).stdout)


def robustness(genome, steps):
    """bipedevo-robustness's report: pushes at half of `steps`, both directions, and frictions."""
    return json.loads(subprocess.run([ROBUSTNESS, "--eval", genome, "--steps", str(steps), "--push-step",
                                      str(steps // 2)], check=True, capture_output=True, text=True).stdout)


def _interrupted(signum, frame):
    raise KeyboardInterrupt


def run_main(main, name, resume_hint):
    """Runs a study tool's MAIN and exits with its code: `kill` counts as Ctrl-C (a master then ends
    its generation), a failed program is named, an interruption says RESUME_HINT."""
    signal.signal(signal.SIGTERM, _interrupted)
    try:
        sys.exit(main())
    except subprocess.CalledProcessError as error:
        print(f"{name}: {' '.join(error.cmd)} failed with exit code {error.returncode}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        print(f"{name}: interrupted; {resume_hint}", file=sys.stderr)
        sys.exit(130)
