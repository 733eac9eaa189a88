"""bipedevo.studies.results: which committed studies a dated note names, and the generated block under
each of its headings."""
import os
import unittest

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
from bipedevo.studies import results

STUDIES = {name: [(1, "/nonexistent"), (2, "/nonexistent")] for name in ("decoupled", "steps5000-damping0.01-decoupled", "steps5000-damping0.01-mirrored-global",
                                 "steps5000-push40worst2resampled-decoupled",
                                 "steps5000-push40worst2resampled-decoupled-champion")}


class NamedStudies(unittest.TestCase):
    def test_folders_with_or_without_their_seed_are_studies_and_plain_words_are_not(self):
        text = ("The decoupled controller, global sensing: genomes under data/reproduction/decoupled-seed1 and "
                "`steps5000-push40worst2resampled-decoupled-champion`, then steps5000-push40worst2resampled-decoupled-seedN.")
        self.assertEqual(results.named_studies(text, STUDIES),
                         ["decoupled", "steps5000-push40worst2resampled-decoupled-champion",
                          "steps5000-push40worst2resampled-decoupled"])

    def test_a_shells_braces_name_each_study(self):
        text = "genomes under data/reproduction/steps5000-damping0.01-{decoupled,mirrored-global}-seedS, re-run"
        self.assertEqual(results.named_studies(text, STUDIES),
                         ["steps5000-damping0.01-decoupled", "steps5000-damping0.01-mirrored-global"])

    def test_a_name_that_is_no_committed_study_is_not_one(self):
        self.assertEqual(results.named_studies("bipedevo-master and steps5000-push99-decoupled-seed3", STUDIES), [])


class NoteBlocks(unittest.TestCase):
    NOTE = "# A note\n\nIntro.\n\n## 2026-12-18: one\n\nRuns under data/reproduction/decoupled-seed1.\n\n## 2026-12-19: two\n\nNone named.\n"

    def test_a_block_goes_under_each_heading_that_names_a_study_and_nowhere_else(self):
        out = results.with_note_blocks(self.NOTE, STUDIES, {})
        self.assertEqual(out.count(results.NOTE_BEGIN), 1)
        self.assertIn("## 2026-12-18: one\n" + results.NOTE_BEGIN + "\n*The tables now", out)
        self.assertIn("decoupled (seeds 1-2): 0 / 0; -; -.*\n" + results.NOTE_END + "\n\nRuns under", out)

    def test_writing_again_gives_the_same_note_and_a_stale_block_goes(self):
        once = results.with_note_blocks(self.NOTE, STUDIES, {})
        self.assertEqual(results.with_note_blocks(once, STUDIES, {}), once)
        self.assertEqual(results.with_note_blocks(once, {}, {}), self.NOTE)


if __name__ == "__main__":
    unittest.main()
