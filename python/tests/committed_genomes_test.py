"""Every committed genome (data/reproduction/, data/studies/, data/algorithms/) re-evaluates to the fitness its file
records, bit for bit (`bipedevo-worker --eval`, the file's own settings), on the built-in body and on
its body exported to URDF and read back (`--export-urdf`, `--body`), a genome evolved on a body from a
file on that file (docs/bodies/NAME.urdf, NAME the body its file records); and the committed walkers
judged by criterion v2 (docs/MODEL.md) are measured as docs/REPRODUCTION.md says."""
import glob
import json
import os
import subprocess
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
from bipedevo import paths
from bipedevo.studies import gait
from bipedevo.studies import rerun

GENOMES = sorted(glob.glob(os.path.join(TOP, "data", "reproduction", "*", "best.json")) +
                 glob.glob(os.path.join(TOP, "data", "studies", "*", "*", "best.json")) +
                 glob.glob(os.path.join(TOP, "data", "studies", "*", "*", "elites", "*.json")) +
                 glob.glob(os.path.join(TOP, "data", "algorithms", "*", "best.json")))


def body_file(path):
    """The committed URDF file of the body a genome file records, or None for the paper's biped."""
    with open(path) as f:
        body = json.load(f).get("body")
    return None if body is None else os.path.join(TOP, "docs", "bodies", body["name"] + ".urdf")


ON_BODIES = [g for g in GENOMES if body_file(g)]
BUILT_IN = [g for g in GENOMES if not body_file(g)]


def reevaluated(path):
    body = body_file(path)
    out = subprocess.run([paths.program("bipedevo-worker"), "--eval", path] + (["--body", body] if body else []), check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)["fitness"]


def assert_recorded(test, evaluate, genomes=GENOMES):
    """Every genome of GENOMES, evaluated by EVALUATE(path), walks the fitness its file records."""
    with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        fitnesses = list(pool.map(evaluate, genomes))
    for path, fitness in zip(genomes, fitnesses):
        with open(path) as f:
            recorded = json.load(f)["fitness"]
        test.assertEqual(fitness.hex(), float(recorded).hex(), os.path.relpath(path, TOP))


class CommittedGenomes(unittest.TestCase):
    def test_every_committed_genome_reevaluates_to_its_recorded_fitness_bit_for_bit(self):
        self.assertGreater(len(GENOMES), 200)
        # The quadruped study's bests (data/studies/quadruped/) among them, on their body's file.
        self.assertGreaterEqual(len([g for g in ON_BODIES if "/quadruped/" in g]), 12)
        assert_recorded(self, reevaluated)


def reevaluated_from_urdf(path):
    """The genome exported as URDF (--export-urdf) and evaluated on that body (--body)."""
    with tempfile.TemporaryDirectory() as scratch:
        body = os.path.join(scratch, "body.urdf")
        with open(body, "w") as f:
            subprocess.run([paths.program("bipedevo-worker"), "--export-urdf", path], check=True, stdout=f, text=True)
        out = subprocess.run([paths.program("bipedevo-worker"), "--eval", path, "--body", body], check=True, capture_output=True, text=True).stdout
    result = json.loads(out)
    assert result["body"] == "paper-biped", result
    return result["fitness"]


class CommittedGenomesFromTheirUrdf(unittest.TestCase):
    def test_every_committed_genome_on_its_body_read_from_urdf_walks_its_recorded_fitness_bit_for_bit(self):
        assert_recorded(self, reevaluated_from_urdf, BUILT_IN)


def judged(study, steps=5000):
    with tempfile.TemporaryDirectory() as scratch:
        trace = os.path.join(scratch, "trace.csv")
        rerun.paper_test(os.path.join(TOP, "data", "reproduction", study, "best.json"), steps, trace)
        return gait.analyse(gait.load(trace), steps)


class RealWalkersUnderCriterionV2(unittest.TestCase):
    # Headline walkers of docs/REPRODUCTION.md: they walk by v1 and pass every test of v2 but the foot
    # clearance, which no committed walker reaches in its 5000-step re-run (their feet lift 0.003-0.019
    # L at the peak of a swing, against v2's 0.02 L).
    WALKERS = ("steps5000-push40worst2resampled-decoupled-seed1",
               "then60-clean1push40worst3resampled-frombest-body-mirrored-global-seed1")

    def test_the_headline_walkers_fail_v2_only_by_their_foot_clearance(self):
        for study in self.WALKERS:
            r = judged(study)
            self.assertTrue(r["walks_stably"], study)
            self.assertEqual(r["v2"]["failed"], ["clearance_L"], study)
            self.assertGreater(r["v2"]["values"]["clearance_L"], 0.005, study)
            self.assertAlmostEqual(r["v2"]["values"]["hip_pitch_phase_lag_deg"], 180.0, delta=10, msg=study)

    def test_a_committed_walker_passes_every_test_of_v2_over_20000_steps(self):
        # One of the bests docs/REPRODUCTION.md names as walking by v2 on the longer walk's second half.
        r = judged("steps5000-push40friction0.5x1resampled-decoupled-seed6", 20000)
        self.assertTrue(r["v2"]["walks"], r["v2"]["failed"])
        self.assertGreaterEqual(r["v2"]["values"]["clearance_L"], 0.02)
        self.assertEqual(r["v2"]["values"]["flight_rows"], 0)

    def test_a_walker_that_stops_running_fails_v2_as_v1(self):
        r = judged("decoupled-seed1")
        self.assertFalse(r["walks_stably"])
        self.assertIn("completed", r["v2"]["failed"])


class DescriptorsAgreeWithGaitPy(unittest.TestCase):
    # Literal bests that stop before 5000 steps, and lasting walkers of both controllers.
    GENOMES = ("data/reproduction/decoupled-seed1", "data/reproduction/global-seed2",
               "data/studies/heldout/decoupled-seed101",
               "data/reproduction/steps5000-push40worst2resampled-decoupled-seed1",
               "data/reproduction/then60-clean1push40worst3resampled-frombest-body-mirrored-global-seed1")

    def test_the_workers_descriptors_are_gait_pys_of_the_same_trace(self):
        stops = set()
        for folder in self.GENOMES:
            with tempfile.TemporaryDirectory() as scratch:
                trace = os.path.join(scratch, "trace.csv")
                out = subprocess.run([paths.program("bipedevo-worker"), "--eval", os.path.join(TOP, folder, "best.json"), "--steps", "5000",
                                      "--trace", trace], check=True, capture_output=True, text=True).stdout
                result = json.loads(out)
                expected = gait.descriptors(gait.load(trace))
            stops.add(result["stop"])
            got = result["descriptors"]
            self.assertEqual(sorted(got), sorted(gait.DESCRIPTORS), folder)
            for name in gait.DESCRIPTORS:
                if expected[name] is None:
                    self.assertIsNone(got[name], f"{folder}: {name}")
                else:
                    # The trace holds 9 significant digits; counts and lags agree exactly.
                    self.assertAlmostEqual(got[name], expected[name], delta=1e-7 * max(1.0, abs(expected[name])),
                                           msg=f"{folder}: {name}")
        self.assertGreater(len(stops), 1, "walks that stop early and walks that complete")


if __name__ == "__main__":
    unittest.main()
