"""The committed maps of gaits (data/studies/maps*/, bipedevo.studies.maps): every elite of every archive
re-evaluates (`bipedevo-worker --eval`, the run's own settings) to the fitness and the descriptors
its archive records, bit for bit, and lies in the cell its descriptors give."""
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
from bipedevo.examples.map_elites import cell_of  # the client-side MAP-Elites' grid, checked against the master's

# The committed studies and their runs: the knee and frequency grids (4 controllers x seeds 1-3) and
# the held-out knee maps (docs/studies/preregistration-maps.md: 2 controllers x seeds 101-103).
STUDIES = {"maps": 12, "maps-frequency": 12, "maps-heldout": 6}
RUNS = sorted(os.path.dirname(p) for study in STUDIES
              for p in glob.glob(os.path.join(TOP, "data", "studies", study, "*", "archive.json")))


def reevaluated(job):
    genome, scratch, index = job
    path = os.path.join(scratch, f"{index}.json")
    with open(path, "w") as f:
        json.dump(genome, f)
    return json.loads(subprocess.run([paths.program("bipedevo-worker"), "--eval", path], check=True, capture_output=True, text=True).stdout)


class CommittedMaps(unittest.TestCase):
    def test_every_elite_reevaluates_to_its_recorded_fitness_and_descriptors_bit_for_bit(self):
        for study, runs in STUDIES.items():
            self.assertEqual(sum(os.path.basename(os.path.dirname(r)) == study for r in RUNS), runs, study)
        for run in RUNS:
            with open(os.path.join(run, "archive.json")) as f:
                archive = json.load(f)
            with open(os.path.join(run, "config.json")) as f:
                config = json.load(f)
            elites = archive["elites"]
            self.assertGreater(len(elites), 0, run)
            genomes = [{"controller": config["controller"], "genes": e["genes"], "settings": config["model"],
                        "evaluation_steps": config["steps"]} for e in elites]
            with tempfile.TemporaryDirectory() as scratch, ThreadPoolExecutor(os.cpu_count() or 1) as pool:
                results = list(pool.map(reevaluated, [(g, scratch, i) for i, g in enumerate(genomes)]))
            for e, r in zip(elites, results):
                where = f"{os.path.basename(run)} cell {e['cell']}"
                self.assertEqual(r["fitness"].hex(), float(e["fitness"]).hex(), where)
                self.assertEqual((r["steps"], r["stop"]), (e["steps"], e["stop"]), where)
                self.assertEqual(r["descriptors"], e["descriptors"], where)
                shape = archive["shape"]
                names = [d["name"] for d in shape["descriptors"]]
                ranges = [(d["min"], d["max"]) for d in shape["descriptors"]]
                self.assertEqual(cell_of(e["descriptors"], names, ranges, shape["cells"]), e["cell"], where)


if __name__ == "__main__":
    unittest.main()
