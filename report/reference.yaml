# Published results the report compares with, copied from params/sources/REFERENCE_RESULTS.md
# (the thesis, J. Morago Guijarro 2008, chapter 4, which quotes G. Taga, Biol. Cybern. 73
# (1995) 113-121, for the Taga column), and Taga's own Part I ranges (Taga 1995 I p. 104,
# params/sources/PUBLISHED.md 1.9, the taga1 column). Ranges are the multiplicative change of a
# parameter group within which gait stays stable: [low, high] as factors (-11 % -> 0.89).
source: "thesis chapter 4 and Taga 1995 Part II as quoted by it (params/sources/REFERENCE_RESULTS.md); taga1: Taga 1995 Part I p. 104 (params/sources/PUBLISHED.md)"
# The robustness groups' ranges (thesis 4.7.1-4.7.5, Taga's Parts I and II) are each group's
# `reference` in params/groups.yaml, beside the paths the group scales (build.reference()).
# Thesis 4.5: the mean global angle and its rate per global state in its steady walking, the
# symmetric states averaged (sg1 = sg4, sg2 = sg5, sg3 = sg6), rad and rad/s.
per_state: {section: "4.5", phi: [1.7193, 1.4738, 1.7434], dphi: [1.3358, 1.2488, 1.1757]}
steady:
  time_step_ms: {section: "4.1", thesis: 0.13}
  stick_every_s: {section: "4.1", thesis: 0.09}   # the spacing of the thesis's stick figures
# The qualitative claims the report checks, and how each is read (choice: the thesis states
# them in words, these are our readings of the words).
claims:
  abdomen_twice: {section: "4.1", ratio: [1.6, 2.4]}          # "twice the frequency": this band
  phi_rises_slowly: {section: "4.1", rising_fraction: 0.6}    # Phi rising more than this share of the time
  weight_dphi_amp_same: {section: "4.4.2", relative: 0.2}     # "about the same": within this fraction
  # "speed increases with F" (4.7.2, Fig. 4.21): over every stable point of the range containing
  # 1, Spearman's rank correlation of speed with F at least min_rho (report/claims.py); fewer
  # than min_points stable points: undecided (n/a)
  speed_rises_with_F: {section: "4.7.2", min_rho: 0.7, min_points: 5}
  # "when released, its amplitude increases" (4.4.1): the largest Phi amplitude of the strides
  # from the push's above the largest of the strides before it (report/claims.py)
  push_phi_amplitude_rises: {section: "4.4.1", strides_before: 3, strides_after: 2}
