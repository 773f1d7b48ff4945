# The robustness groups: which numbers a scheduled `scale` or `set` with `group: NAME` changes
# (c/README.md, "Schedule"). The simulator reads this file for every model of
# params/models/ (the groups file of a model is groups.yaml in the folder above the model
# file's own: include/load.h) and gives every number the groups whose paths cover it; a
# change's group must be one of these names.
#
# A group:
#   paths:     parameter paths, as a change's `path:` takes them (a path is its number and every
#              number under it), `*` standing for any one name or index: impedance.*.k is the k
#              of every impedance row
#   meaning:   one line, the report's words for it
#   section:   the thesis's section that defines it (optional)
#   reference: the published stable ranges of its factor that the report compares with
#              (optional; [low, high]: -11 % is 0.89): thesis, taga (Taga 1995 Part II as the
#              thesis quotes it), taga1 (Taga 1995 Part I p. 104). The pipeline's config
#              (`robustness.groups`) needs a `reference` for each group it sweeps; `{}` says
#              that none is published.
# A new group is this file, its scenario (a `scale` of the group: params/thesis/robustness-*.yaml
# show one) and its line in pipeline/config/config.yaml (tests/README.md).
source: "thesis (J. Morago Guijarro 2008) 4.7.1-4.7.5; the ranges copied from params/sources/REFERENCE_RESULTS.md (chapter 4, quoting G. Taga, Biol. Cybern. 73 (1995) 113-121) and Taga 1995 Part I p. 104 (params/sources/PUBLISHED.md 1.9)"
groups:
  weights:
    section: "4.7.1"
    meaning: "neural connections (all w_ij)"
    paths: [neurons.w0, neurons.wk]
    reference: {thesis: [0.89, 1.11], taga: [0.75, 2.00], taga1: [0.50, 2.00]}
  feedback:
    section: "4.7.2"
    meaning: "sensory inputs (S_i x F from t = 3 s)"
    paths: [neurons.feedback_scale]
    reference: {thesis: [0.80, 1.50], taga: [0.85, 1.35], taga1: [0.85, 1.35]}
  impedance:
    section: "4.7.3"
    meaning: "impedance parameters"
    paths: [impedance.*.k, impedance.*.b]
    reference: {thesis: [0.60, 1.20], taga: [0.80, 1.50], taga1: [0.80, 1.50]}
  rhythmic:
    section: "4.7.4"
    meaning: "rhythmic force controller (p_1..p_18)"
    paths: [muscles.*.terms.*.gain, muscles.*.terms.*.gain_per_state]
    reference: {thesis: [0.50, 1.15], taga: [0.90, 1.10], taga1: [0.90, 1.10]}
  time_constants:
    section: "4.7.5"
    meaning: "neuron time constants (tau, tau')"
    paths: [neurons.tau, neurons.tau_prime]
    reference: {thesis: [0.95, 1.10], taga: [0.90, 1.10], taga1: [0.90, 1.10]}
