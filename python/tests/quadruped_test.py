"""The quadruped study's page (docs/studies/quadruped.md) says what its committed runs show: its
tables are what `bipedevo.studies.quadruped report` measures now (each best re-evaluated to its recorded
fitness bit for bit, then walked 5000 steps and judged over four feet)."""
import argparse
import os
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
from bipedevo.studies import quadruped

PAGE = os.path.join(TOP, "docs", "studies", "quadruped.md")


def report(docs, body, steps=quadruped.JUDGED_STEPS):
    """The tables `quadruped.py report --steps STEPS` gives now for the runs under docs/studies/DOCS on
    docs/bodies/BODY."""
    return subprocess.run([sys.executable, "-m", "bipedevo", "quadruped", "report", "--docs",
                           os.path.join(TOP, "data", "studies", docs), "--body", os.path.join(TOP, "docs", "bodies", body),
                           "--steps", str(steps)], check=True, capture_output=True, text=True).stdout.strip()


def page_tables(path, steps=quadruped.JUDGED_STEPS):
    """The tables a page holds between the markers of the report over STEPS."""
    begin, end = quadruped.markers(steps)
    with open(path) as f:
        return f.read().split(begin, 1)[1].split(end, 1)[0].strip()


class QuadrupedStudy(unittest.TestCase):
    def test_the_page_holds_the_tables_the_committed_runs_give(self):
        out = report("quadruped", "quadruped.urdf")
        self.assertEqual(page_tables(PAGE), out)
        for controller in quadruped.CONTROLLERS:
            self.assertEqual(sum(1 for line in out.splitlines() if line.startswith(f"| {controller}-seed")), 6, controller)


class LaterQuadrupedStudies(unittest.TestCase):
    """The pages of the studies after the first (the 300-generation extension, the headed body chosen
    by the pilot, the headed body judged over 20000 steps, the Unitree A1 and H1 as shipped): their tables are what the report
    measures of their committed runs, on their body, over each length the page reports."""
    PAGES = (("quadruped-300.md", "quadruped-300", "quadruped.urdf", (5000,)),
             ("quadruped-headed.md", "quadruped-headed", "quadruped-headed.urdf", (5000,)),
             ("quadruped-20000.md", "quadruped-20000", "quadruped-headed.urdf", (20000, 5000)),
             ("unitree-a1.md", "unitree-a1", "unitree-a1/a1.urdf", (5000,)),
             ("unitree-h1.md", "unitree-h1", "unitree-h1/h1.urdf", (5000,)))

    def test_each_page_holds_the_tables_its_committed_runs_give(self):
        for page_name, docs, body, lengths in self.PAGES:
            for steps in lengths:
                with self.subTest(page=page_name, steps=steps):
                    out = report(docs, body, steps)
                    self.assertEqual(page_tables(os.path.join(TOP, "docs", "studies", page_name), steps), out)
                    self.assertIn("| decoupled-seed", out)
                    self.assertIn(f"| completed {steps} steps |", out)


class QuadrupedRun(unittest.TestCase):
    """What `quadruped.py run` asks of the master: a run folder with a checkpoint resumes; a new run
    starts with its arm's controller and model flags (the service itself is tests/e2e/body_test.sh's)."""

    def commands(self, arms, seeds, make):
        with tempfile.TemporaryDirectory() as tmp:
            bin_dir, runs, docs = (os.path.join(tmp, d) for d in ("bin", "runs", "docs"))
            os.makedirs(bin_dir)
            for program in ("bipedevo-master", "bipedevo-worker"):
                path = os.path.join(bin_dir, program)
                with open(path, "w") as f:
                    f.write("#!/bin/sh\n")
                os.chmod(path, 0o755)
            make(runs)
            seen = []

            def service(command, workers):
                seen.append(command)
                out = command[command.index("--resume") + 1] if "--resume" in command else command[command.index("--out") + 1]
                os.makedirs(out, exist_ok=True)
                for name in quadruped.KEPT:
                    open(os.path.join(out, name), "w").close()

            args = argparse.Namespace(bin=bin_dir, controllers=arms, seeds=seeds, runs=runs, docs=docs, workers=2,
                                      generations=300, body=quadruped.BODY)
            with mock.patch.object(quadruped, "run_on_service", service):
                quadruped.run(args)
            return [[os.path.basename(c[0])] + [a.replace(tmp, "TMP") for a in c[1:]] for c in seen]

    def test_a_checkpointed_run_resumes_and_a_new_one_starts_with_its_arms_flags(self):
        def make(runs):
            os.makedirs(os.path.join(runs, "decoupled-seed4"))
            open(os.path.join(runs, "decoupled-seed4", "checkpoint.json"), "w").close()

        commands = self.commands("decoupled,body-mirrored-global", "4", make)
        self.assertEqual(commands[0], ["bipedevo-master", "--resume", "TMP/runs/decoupled-seed4", "--generations", "300",
                                       "--status-bind", "", "--log-level", "warn"])
        self.assertEqual(commands[1][:10], ["bipedevo-master", "--controller", "global", "--heading-input", "mirrored",
                                            "--global-position-frame", "body", "--seed", "4", "--body"])
        self.assertEqual(commands[1][11:], ["--population", "200", "--steps", "2000", "--generations", "300", "--out",
                                            "TMP/runs/body-mirrored-global-seed4", "--status-bind", "", "--log-level",
                                            "warn"])


if __name__ == "__main__":
    unittest.main()
