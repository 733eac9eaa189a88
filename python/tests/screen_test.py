"""bipedevo.studies.screen: the pre-registered bar's arithmetic (docs/studies/preregistration-screen.md)."""
import unittest

from bipedevo.studies import screen


def analysis(completed=True, alternation=1.0, footfalls=(4, 4), progress=2.0, spread=0.1):
    return {"completed": completed, "alternation": alternation, "left": {"footfalls_second_half": footfalls[0]},
            "right": {"footfalls_second_half": footfalls[1]}, "progress_second_half_ul": progress,
            "cycle_spread_rad": spread}


def level(decoupled, global_, global_complete=6):
    runs = lambda e1, e2: {"E1": e1, "E2": e2, "E3": 0, "E4": 0, "v1": 0, "v2": 0, "runs": 6}  # noqa: E731
    return {"decoupled": runs(decoupled, 0), "global": runs(global_, global_complete), "complete": True,
            "E1_both": decoupled + global_}


class Screen(unittest.TestCase):
    def test_e1_is_v1s_tests_on_the_selection_walk_with_four_landings_a_foot(self):
        self.assertTrue(screen.e1_gait(analysis()))
        self.assertFalse(screen.e1_gait(analysis(footfalls=(4, 3))))
        self.assertFalse(screen.e1_gait(analysis(completed=False)))
        self.assertFalse(screen.e1_gait(analysis(alternation=0.79)))
        self.assertFalse(screen.e1_gait(analysis(progress=0.9)))
        self.assertFalse(screen.e1_gait(analysis(spread=None)))

    def test_fisher_one_sided_matches_the_plans_figures(self):
        # The plan: against a baseline of 0 of 12, an improvement needs at least 4 of 12.
        self.assertGreater(screen.fisher_one_sided(3, 12, 0, 12), 0.05)
        self.assertLess(screen.fisher_one_sided(4, 12, 0, 12), 0.05)
        self.assertAlmostEqual(screen.fisher_one_sided(0, 12, 0, 12), 1.0)
        self.assertAlmostEqual(screen.fisher_one_sided(12, 12, 0, 12), 1 / 2704156)

    def test_the_combination_takes_each_factors_best_level_above_the_literal_one(self):
        counts = {"literal": level(1, 1)}
        for name in sum(screen.FACTORS.values(), ()):
            counts[name] = level(1, 1)
        counts["dt0.008"] = level(3, 2)
        counts["dt0.01"] = level(3, 2)   # a tie: the level nearer the literal value (dt0.008)
        counts["gain6"] = level(2, 1)
        counts["torque20"] = level(1, 0)
        self.assertEqual(screen.combination(counts), {"dt": "dt0.008", "gain": "gain6"})
        del counts["mutations14"]
        self.assertIsNone(screen.combination(counts))


if __name__ == "__main__":
    unittest.main()
