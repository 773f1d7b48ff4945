"""Python side of the Taga reproduction: running the simulator, calibration, pipeline steps.

Three layers, each importing only those below it (pyproject.toml's import-linter contracts,
checked by `make lint`; report/ sits on top of all three):

- the simulator's client: runner (every call of build/taga), trace (a run's files), atomic
  (writes a reader never sees half of), naming (run folders), yamltext (YAML both sides read), safejson (the bounded reader of the
  cache's JSON files);
- the analysis of runs: gait (the gait card), objective and gaitobjective (the calibration's
  objectives), sweep (stable intervals), sourcekinds (where each value comes from);
- the pipeline and the calibration: pconfig (the config and its plan), stamps and validate (the
  cache), cycle (the converged walk chapter 4 starts from), batch and run_one (the runs), search, sweep_step, pushmap, atlas, joints, regress, reportplan,
  provenance, calibrate, functions, scan1991, samerun.
"""
