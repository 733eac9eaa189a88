"""bipedevo.studies.bars: bars passed counted from a trace's feet, and the committed page is the data's:
a committed walker walked over the bars again gives its committed row, and the page is written
from the committed rows (needs the worker)."""
import json
import os
import tempfile
import unittest

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
from bipedevo.studies import bars

DATA = os.path.join(TOP, "data", "studies", "bars", "bars.json")
PAGE = os.path.join(TOP, "docs", "studies", "bars.md")


class Bars(unittest.TestCase):
    def test_a_bar_is_passed_when_both_feet_are_beyond_its_far_face(self):
        first = bars.BAR_FIRSTS_UL[0]
        far = first + bars.BAR_DEPTH_UL
        feet = lambda left, right: {"left_foot_x": [0.0, left], "right_foot_x": [0.0, right]}  # noqa: E731
        self.assertEqual(bars.bars_passed(feet(far - 0.01, 3.0), first), 0)
        self.assertEqual(bars.bars_passed(feet(far + 0.01, 3.0), first), 1)
        self.assertEqual(bars.bars_passed(feet(far + 4 * bars.BAR_SPACING_UL + 0.01, 9.0), first), 5)
        self.assertEqual(bars.bars_passed(feet(-1.0, -1.0), first), 0)

    def test_a_committed_walker_walks_its_committed_row_again(self):
        with open(DATA) as f:
            rows = json.load(f)
        row = next(r for r in rows if r["name"] == "steps5000-push40worst2resampled-decoupled-seed1")
        genome = os.path.join(TOP, "data", "reproduction", row["name"], "best.json")
        with tempfile.TemporaryDirectory() as scratch:
            again = {"group": row["group"], "name": row["name"]} | bars.measure(genome, scratch)
        self.assertEqual(json.loads(json.dumps(again)), row)

    def test_the_page_is_written_from_the_committed_rows(self):
        with open(DATA) as f:
            rows = json.load(f)
        with open(PAGE) as f:
            self.assertEqual(f.read(), bars.table(rows))


if __name__ == "__main__":
    unittest.main()
