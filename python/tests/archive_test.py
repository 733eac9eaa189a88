"""bipedevo.studies.archive on a small archive with known answers."""
import json
import math
import os
import tempfile
import unittest

from bipedevo.studies import archive


def elite(cell, coordinates, fitness, lag, frequency):
    return {"cell": cell, "coordinates": coordinates, "genome_id": cell, "fitness": fitness, "steps": 2000,
            "stop": "completed", "descriptors": {"phase_lag": lag, "step_frequency": frequency, "veer": None},
            "genes": [0.0]}


class Archive(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp()
        shape = {"cells": 4, "descriptors": [{"name": "phase_lag", "min": 0, "max": 360},
                                             {"name": "step_frequency", "min": 0, "max": 8}]}
        elites = [elite(9, [2, 1], 5.0, 190.0, 2.5), elite(0, [0, 0], -1.0, 10.0, 0.5), elite(15, [3, 3], 2.0, 300, 7)]
        with open(os.path.join(self.folder, "archive.json"), "w") as f:
            json.dump({"shape": shape, "batch": 3, "elites": elites}, f)

    def test_the_summary_counts_cells_and_adds_only_forward_fitness(self):
        s = archive.summary(archive.load(self.folder))
        self.assertEqual((s["elites"], s["cells"]), (3, 16))
        self.assertAlmostEqual(s["coverage"], 3 / 16)
        self.assertAlmostEqual(s["qd_score"], 7.0)
        self.assertEqual(s["best"]["cell"], 9)

    def test_the_table_lists_the_fittest_first(self):
        text = archive.table(archive.load(self.folder), top=2)
        self.assertIn("3 elites of 16 cells (18.8%), QD-score 7.00", text)
        rows = [line for line in text.splitlines() if line.startswith("  | ") and "---" not in line][1:]
        self.assertEqual(len(rows), 2)
        self.assertTrue(rows[0].startswith("  | 9 | (2, 1) | 5.000 | completed | 190.000 | 2.500 |"), rows[0])

    def test_the_grid_puts_the_first_descriptor_across(self):
        grid = archive.grid_of(archive.load(self.folder))
        self.assertEqual(grid[1][2], 5.0)
        self.assertEqual(grid[3][3], 2.0)
        self.assertTrue(math.isnan(grid[2][2]))

    def test_a_folder_without_an_archive_is_named(self):
        with self.assertRaisesRegex(ValueError, "not a MAP-Elites archive"):
            archive.load(tempfile.mkdtemp())


if __name__ == "__main__":
    unittest.main()
