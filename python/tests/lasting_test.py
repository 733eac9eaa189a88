"""bipedevo.studies.lasting's seed lists, push bars, push-bar yardsticks and continued studies."""
import os
import tempfile
import unittest

from bipedevo.studies import lasting


class SeedsTest(unittest.TestCase):
    def test_ranges_and_lists_read_in_order(self):
        self.assertEqual(lasting.parse_seeds("1-3"), [1, 2, 3])
        self.assertEqual(lasting.parse_seeds("1,4-5"), [1, 4, 5])

    def test_bad_ranges_are_refused(self):
        for text in ("0-2", "3-1", "a", "1-", ""):
            with self.assertRaises(ValueError, msg=text):
                lasting.parse_seeds(text)

    def test_the_text_of_seeds_reads_back_as_them(self):
        for seeds in ([1, 2, 3, 4, 5, 6], [1, 4], [5, 1, 4], [3], [1, 2, 3, 5, 7, 8, 12]):
            text = lasting.seeds_text(seeds)
            self.assertEqual(lasting.parse_seeds(text), sorted(seeds), text)
        self.assertEqual(lasting.seeds_text([1, 4, 5]), "1,4-5")  # not "1-5": seeds 2 and 3 were not run


class BarTest(unittest.TestCase):
    def test_a_bar_reads_lateral_then_frontal(self):
        self.assertEqual(lasting.parse_bar("40/30"), {"lateral": 40.0, "frontal": 30.0})
        self.assertEqual(lasting.parse_bar("60/7.5"), {"lateral": 60.0, "frontal": 7.5})

    def test_a_walker_withstands_a_bar_only_both_ways(self):
        bar = lasting.parse_bar("40/30")
        self.assertTrue(lasting.withstands({"lateral": 40.0, "frontal": 40.0}, bar))
        self.assertFalse(lasting.withstands({"lateral": 80.0, "frontal": 20.0}, bar))
        self.assertFalse(lasting.withstands({"lateral": 20.0, "frontal": 80.0}, bar))

    def test_item_1_asks_a_walker_to_last_and_withstand_the_bar(self):
        bar = lasting.parse_bar("40/30")
        strong = {"lateral": 80.0, "frontal": 40.0}
        self.assertTrue(lasting.lasts_and_withstands(dict(strong, long_gait={"walks_stably": True}), bar))
        self.assertFalse(lasting.lasts_and_withstands(dict(strong, long_gait={"walks_stably": False}), bar))
        weak = {"lateral": 20.0, "frontal": 40.0, "long_gait": {"walks_stably": True}}
        self.assertFalse(lasting.lasts_and_withstands(weak, bar))

    def test_bad_bars_are_refused_by_name(self):
        for text in ("40", "40/30/20", "a/b", "-1/30", ""):
            with self.assertRaisesRegex(ValueError, "--bar", msg=text):
                lasting.parse_bar(text)


def position_frame(flags):
    """Where global sensing's position inputs are measured from, by a study's flags."""
    return flags[flags.index("--global-position-frame") + 1] if "--global-position-frame" in flags else "world"


class ReferenceTest(unittest.TestCase):
    def test_each_study_is_measured_against_a_noiseless_study_with_its_inputs(self):
        studies = {study: flags for _, study, _, flags in lasting.STUDIES}
        for controller, study, _, flags in lasting.STUDIES:
            reference = lasting.reference_of(controller, study)
            self.assertIn(reference, studies, study)
            self.assertEqual(position_frame(studies[reference]), position_frame(flags), study)

    def test_a_champion_study_ranks_the_runs_of_a_study_with_its_controller_and_flags(self):
        studies = {study: (controller, flags) for controller, study, _, flags in lasting.STUDIES}
        for champion_study, source in lasting.CHAMPION_OF.items():
            self.assertIn(champion_study, studies)
            self.assertIn(source, studies, champion_study)
            self.assertNotIn(source, lasting.CHAMPION_OF, champion_study)
            self.assertEqual(studies[champion_study], studies[source], champion_study)


class ContinuedTest(unittest.TestCase):
    def test_a_continued_study_starts_from_its_base_run_with_its_controller_and_inputs(self):
        studies = {study: (controller, flags) for controller, study, _, flags in lasting.STUDIES}
        for study, base in {**lasting.CONTINUED, **lasting.FROM_BEST}.items():
            self.assertIn(study, studies)
            self.assertIn(base, studies, study)
            self.assertEqual(studies[study][0], studies[base][0], study)
            self.assertEqual(position_frame(studies[study][1]), position_frame(studies[base][1]), study)
            self.assertIn("initial-population", lasting.how_evolved(studies[study][1], study))

    def test_only_a_finished_base_run_seeds_one(self):
        study, base = next(iter(lasting.CONTINUED.items()))
        with tempfile.TemporaryDirectory() as runs:
            with self.assertRaises(SystemExit) as refused:
                lasting.initial_population(runs, runs, study, 3)
            self.assertIn(f"{base}-seed3, which has not finished", str(refused.exception.code))
            os.makedirs(os.path.join(runs, f"{base}-seed3"))
            open(os.path.join(runs, f"{base}-seed3", "best.json"), "w").close()
            self.assertEqual(lasting.initial_population(runs, runs, study, 3),
                             ["--initial-population", os.path.join(runs, f"{base}-seed3")])
        self.assertEqual(lasting.initial_population(runs, runs, base, 3), [])

    def test_a_study_from_bests_starts_from_the_committed_best(self):
        study, base = next(iter(lasting.FROM_BEST.items()))
        with tempfile.TemporaryDirectory() as docs:
            with self.assertRaises(SystemExit) as refused:
                lasting.initial_population(docs, docs, study, 2)
            self.assertIn(f"{base}-seed2/best.json, which does not exist", str(refused.exception.code))
            os.makedirs(os.path.join(docs, f"{base}-seed2"))
            open(os.path.join(docs, f"{base}-seed2", "best.json"), "w").close()
            self.assertEqual(lasting.initial_population("unused", docs, study, 2),
                             ["--initial-population", os.path.join(docs, f"{base}-seed2", "best.json")])


class CommittedSeedsTest(unittest.TestCase):
    def test_a_seed_committed_earlier_without_its_run_folder_is_not_run_again(self):
        import argparse
        with tempfile.TemporaryDirectory() as top:
            docs, runs = os.path.join(top, "docs"), os.path.join(top, "runs")
            os.makedirs(os.path.join(docs, "decoupled-seed7"))
            open(os.path.join(docs, "decoupled-seed7", "best.json"), "w").close()
            # /bin/false as the master: running it would fail the call.
            args = argparse.Namespace(run="decoupled", seeds="7", runs=runs, docs=docs, master="/bin/false",
                                      generations=None, threads=1, status_bind="")
            lasting.run_study(args)
            self.assertFalse(os.path.exists(runs))


class GenerationsTest(unittest.TestCase):
    def test_a_resumed_run_goes_on_to_its_studys_generations(self):
        self.assertEqual(lasting.generations_flags(("--steps", "5000", "--generations", "150")),
                         ["--generations", "150"])
        self.assertEqual(lasting.generations_flags(("--generations", "150"), 3), ["--generations", "3"])
        self.assertEqual(lasting.generations_flags(("--steps", "5000")), [])


if __name__ == "__main__":
    unittest.main()
