"""bipedevo.studies.plot: a run folder's figure from its stats.csv or qd.csv, and clear refusals."""
import os
import subprocess
import sys
import tempfile
import unittest

GA_HEADER = "generation,best,mean,median,worst,evaluations,cache_hits,completed,fell,twisted,running,unstable,best_id\n"


def write(folder, name, text):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "w") as f:
        f.write(text)


def plot(*args):
    return subprocess.run([sys.executable, "-m", "bipedevo", "plot", *args], capture_output=True, text=True)


class Plot(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.ga = os.path.join(self.tmp, "ga-seed1")
        write(self.ga, "stats.csv", GA_HEADER + "".join(
            f"{g},{1 + g},{0.5 + g / 2},{0.6 + g / 2},-0.1,200,0,{10 * g},{100 - 10 * g},1,89,0,{g}\n" for g in range(5)))
        self.map = os.path.join(self.tmp, "map-seed1")
        write(self.map, "qd.csv", "batch,evaluations,elites,coverage,qd_score,best,best_cell,inserted\n"
              "0,1000,3,0.0075,7.7,3.9,214,3\n1,1200,10,0.025,27.8,6.05,194,16\n")

    def png_of(self, path):
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(path), 10_000)

    def test_a_ga_run_draws_into_its_folder_and_two_runs_share_a_chart(self):
        done = plot(self.ga)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.png_of(os.path.join(self.ga, "fitness.png"))
        other = os.path.join(self.tmp, "ga-seed2")
        write(other, "stats.csv", GA_HEADER + "0,2,1,1,0,200,0,5,95,0,100,0\n1,3,1,1,0,200,0,9,91,0,100,0\n")
        out = os.path.join(self.tmp, "both.png")
        done = plot(self.ga, other, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.png_of(out)

    def test_a_map_elites_run_draws_its_qd_score(self):
        out = os.path.join(self.tmp, "map.png")
        done = plot(self.map, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.png_of(out)

    def test_refusals_name_the_problem(self):
        done = plot(self.tmp)
        self.assertEqual(done.returncode, 2)
        self.assertIn("not a run folder", done.stderr)
        done = plot(self.ga, self.map, "--out", os.path.join(self.tmp, "x.png"))
        self.assertEqual(done.returncode, 2)
        self.assertIn("cannot share a chart", done.stderr)
        empty = os.path.join(self.tmp, "empty")
        write(empty, "stats.csv", GA_HEADER)
        done = plot(empty)
        self.assertEqual(done.returncode, 2)
        self.assertIn("no rows yet", done.stderr)


if __name__ == "__main__":
    unittest.main()
