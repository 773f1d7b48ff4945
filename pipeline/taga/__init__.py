"""Python side of the Taga reproduction: running the simulator, calibration, pipeline steps.

Subpackages by role, in layers that import only those below them (pyproject.toml's
import-linter contracts, checked by `make lint`; report/ sits on top of all of them):

- sweeps/ (the pipeline's steps and searches: batch and sweep_step, search, pushmap, atlas,
  entrain, scan1991), calibration/ (calibrate, CMA-ES; objective and gaitobjective, its
  objectives), and beside them reportplan (what the report's jobs wait for), regress and
  progress;
- run/: a run and its cache: run_one, validate (is a summary valid for its rule), stamps (the
  runs' and the code's hashes), provenance, cycle (the converged walk chapter 4 starts from),
  samerun (two builds, the same results);
- pconfig (the pipeline's config and its plan) and joints (the thesis's joints' runs);
- analysis/: the gait card (card: its measures, bands: its checks against human walking,
  figure: gait.png, gait: the command), gaitinput (what it needs of a run's files), functions (the
  function checks), sweep (stable intervals), sourcekinds (where each value comes from);
- client/: the simulator's client: runner (every call of build/taga), trace (a run's files),
  locate (where the project's files are), atomic (writes a reader never sees half of), naming
  (run folders), yamltext (YAML both sides read), safejson (the bounded reader of the cache's
  JSON files), schemas (the config's and summary.json's contracts).
"""
