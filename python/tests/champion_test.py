"""bipedevo.studies.champion on a small run folder made of committed genomes: the champion is the
candidate that walks farthest on the fresh draws, and its file re-evaluates to its fitness."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
from bipedevo import paths
from bipedevo.studies import champion

PUSHED = [os.path.join(TOP, "data", "reproduction", f"steps5000-push40x2resampled-decoupled-seed{s}", "best.json")
          for s in (1, 4)]
NOISELESS = os.path.join(TOP, "data", "reproduction", "steps5000-decoupled-seed1", "best.json")


def make_run(folder, genomes):
    """A run folder whose generations 0..n-1 have these genome files as their bests."""
    os.makedirs(os.path.join(folder, "generations"))
    for generation, path in enumerate(genomes):
        with open(path) as f:
            genome = json.load(f)
        genome["generation"] = generation
        with open(os.path.join(folder, "generations", f"{generation:04d}.json"), "w") as f:
            json.dump(genome, f)


def fitness_of(path):
    out = subprocess.run([paths.program("bipedevo-worker"), "--eval", path], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["fitness"]


class ChampionTest(unittest.TestCase):
    def setUp(self):
        self.scratch = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.scratch)

    def test_the_champion_walks_farthest_on_fresh_draws_and_reproduces(self):
        run = os.path.join(self.scratch, "run")
        make_run(run, [PUSHED[0], PUSHED[1], PUSHED[0]])  # a genome twice: it competes once
        best, scores = champion.champion(run, last=3, walks=2, steps=1500)
        self.assertEqual([g for g, _ in scores], [1, 2])  # the latest file of each distinct genome
        self.assertEqual(best["fitness"], max(f for _, f in scores))
        self.assertEqual(best["settings"]["evaluation_noise_round"], 4)  # generations 0-2 drew rounds 1-3
        self.assertEqual(best["settings"]["evaluation_noise_trials"], 2)
        self.assertEqual(best["evaluation_steps"], 1500)
        path = os.path.join(self.scratch, "champion.json")
        with open(path, "w") as f:
            json.dump(best, f)
        self.assertEqual(fitness_of(path), best["fitness"])
        with open(PUSHED[best["generation"] % 2]) as f:
            self.assertEqual(best["genes"], json.load(f)["genes"])

    def test_only_the_last_generations_compete(self):
        run = os.path.join(self.scratch, "run")
        make_run(run, [PUSHED[0], PUSHED[1]])
        _, scores = champion.champion(run, last=1, walks=1, steps=500)
        self.assertEqual([g for g, _ in scores], [1])

    def test_a_round_the_run_drew_is_refused(self):
        run = os.path.join(self.scratch, "run")
        make_run(run, [PUSHED[0], PUSHED[1]])
        with self.assertRaisesRegex(ValueError, "round 2 is one the run drew"):
            champion.champion(run, last=2, walks=1, steps=500, draw_round=2)

    def test_the_champion_is_ranked_by_the_mean_of_its_walks_even_from_a_worst_walk_run(self):
        with open(PUSHED[0]) as f:
            genome = json.load(f)
        genome["settings"]["evaluation_trials_fitness"] = "worst"
        post = champion.post_settings(genome, 3, 1000, 9)
        self.assertEqual(post["settings"]["evaluation_trials_fitness"], "mean")
        self.assertEqual(genome["settings"]["evaluation_trials_fitness"], "worst")

    def test_a_run_without_noise_is_refused(self):
        run = os.path.join(self.scratch, "run")
        make_run(run, [NOISELESS])
        with self.assertRaisesRegex(ValueError, "no evaluation noise, pushes or friction changes"):
            champion.champion(run, last=1, walks=1, steps=500)

    def test_a_genome_the_worker_refuses_is_named(self):
        run = os.path.join(self.scratch, "run")
        make_run(run, [PUSHED[0]])
        path = os.path.join(run, "generations", "0000.json")
        with open(path) as f:
            genome = json.load(f)
        genome["genes"] = genome["genes"][:3]
        with open(path, "w") as f:
            json.dump(genome, f)
        with self.assertRaisesRegex(ValueError, "--eval failed on decoupled-seed1"):
            champion.champion(run, last=1, walks=1, steps=500)

    def test_a_folder_that_is_not_a_run_is_refused(self):
        with self.assertRaisesRegex(ValueError, "no generations/ folder"):
            champion.champion(self.scratch, last=1, walks=1, steps=500)


if __name__ == "__main__":
    unittest.main()
