#!/usr/bin/python3
"""The quadruped study's page (docs/studies/quadruped.md) says what its committed runs show: its
tables are what `studies/quadruped.py report` measures now (each best re-evaluated to its recorded
fitness bit for bit, then walked 5000 steps and judged over four feet)."""
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "studies"))
import quadruped  # noqa: E402

PAGE = os.path.join(TOP, "docs", "studies", "quadruped.md")


class QuadrupedStudy(unittest.TestCase):
    def test_the_page_holds_the_tables_the_committed_runs_give(self):
        out = subprocess.run([sys.executable, os.path.join(TOP, "studies", "quadruped.py"), "report"], check=True,
                             capture_output=True, text=True).stdout.strip()
        with open(PAGE) as f:
            page = f.read()
        block = page.split(quadruped.BEGIN, 1)[1].split(quadruped.END, 1)[0].strip()
        self.assertEqual(block, out)
        for controller in quadruped.CONTROLLERS:
            self.assertEqual(sum(1 for line in out.splitlines() if line.startswith(f"| {controller}-seed")), 6, controller)


if __name__ == "__main__":
    unittest.main()
