"""bipedevo for Python: the evaluation service's client (bipedevo.client) and the study library
(bipedevo.studies: gait criteria, descriptors, robustness, study files, results, figures, reports),
with one command, `bipedevo` (bipedevo.cli). Programs are found by bipedevo.paths."""
__version__ = "0.1.0"
