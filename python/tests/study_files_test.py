"""bipedevo.studies.study_files: every study file reads, names what is wrong in a bad one, and agrees with
the seeds committed under data/reproduction/."""
import os
import tempfile
import unittest

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
from bipedevo.studies import study_files

GOOD = '''controller = "decoupled"
label = "a study"
flags = ["--steps", "5000"]
seeds = "1-3,5"
lasting = true
'''


class StudyFiles(unittest.TestCase):
    def write(self, folder, name, text):
        with open(os.path.join(folder, f"{name}.toml"), "w") as f:
            f.write(text)

    def test_a_study_file_reads_with_its_defaults(self):
        with tempfile.TemporaryDirectory() as folder:
            self.write(folder, "mine", GOOD)
            [s] = study_files.load_all(folder)
        self.assertEqual((s.name, s.controller, s.flags, s.seeds), ("mine", "decoupled", ("--steps", "5000"), (1, 2, 3, 5)))
        self.assertFalse(s.champion or s.curve or s.start_from)

    def test_a_bad_file_is_refused_naming_the_file_and_the_key(self):
        cases = {GOOD + "colour = 3\n": "unknown key 'colour'",
                 GOOD.replace('lasting = true\n', ''): "missing 'lasting'",
                 GOOD.replace('"decoupled"', '"tripod"'): "controller must be one of",
                 GOOD.replace('"1-3,5"', '"3-1"'): "seeds: bad seed range '3-1'",
                 GOOD.replace('flags = ["--steps", "5000"]', 'flags = "--steps 5000"'): "'flags' must be a list",
                 GOOD + '[start]\nfrom = "somewhere"\nstudy = "x"\n': "[start] needs from",
                 "controller = ": "not TOML"}
        for text, message in cases.items():
            with tempfile.TemporaryDirectory() as folder:
                self.write(folder, "bad", text)
                with self.assertRaises(ValueError) as refused:
                    study_files.load_all(folder)
                self.assertIn("bad.toml", str(refused.exception))
                self.assertIn(message, str(refused.exception))

    def test_a_study_naming_a_study_without_a_file_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            self.write(folder, "later", GOOD + '[start]\nfrom = "best"\nstudy = "earlier"\n')
            with self.assertRaises(ValueError) as refused:
                study_files.load_all(folder)
            self.assertIn("later.toml: [start] study 'earlier' has no study file", str(refused.exception))

    def test_every_study_file_names_the_seeds_committed_for_it(self):
        docs = os.path.join(TOP, "data", "reproduction")
        folders = set(os.listdir(docs))
        studies = study_files.load_all()
        self.assertGreater(len(studies), 50)
        for s in studies:
            committed = sorted(int(f[len(s.name) + 5:]) for f in folders
                               if f.startswith(s.name + "-seed") and f[len(s.name) + 5:].isdigit())
            self.assertEqual(list(s.seeds), committed, s.name)
        # And every committed study (but the champion re-rankings, which their study's file names) has a file.
        names = {s.name for s in studies} | {f"{s.name}-champion" for s in studies if s.champion}
        prefixes = {f.rsplit("-seed", 1)[0] for f in folders if "-seed" in f}
        self.assertEqual(prefixes - names, set())


if __name__ == "__main__":
    unittest.main()
