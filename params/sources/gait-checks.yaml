# The gait card's checks and human reference bands (read by pipeline/taga/analysis/gait.py).
# Checks: the first card's 19 and those a second revision added; each names where its band
# comes from (NORMS.md: params/sources/NORMS.md, the textbook values of human walking; "choice"
# where NORMS.md gives no number and the project chose one; "project choice" for a band the
# project set itself, which the report leaves out of its human column).
# `value` is a dotted path into gait.json (`*` matches every key
# at that level, e.g. each foot or each joint; the check passes when every matched value is inside
# the band). Every band has both ends (so that no loophole passes): `band: [lo, hi]`, inclusive, or
# `band_by_speed: {speeds: [v_slow, v_free], bands: [[lo, hi], [lo, hi]]}` where NORMS.md gives a
# value at slow (~1.0 m/s) and at free speed (~1.3-1.4 m/s, taken as 1.35): each end is
# interpolated linearly at the card's measured speed (spatiotemporal.speed.mean) and held at the
# nearer column's value outside [v_slow, v_free].
# Joint angles: NORMS.md gives means with "SD about 5 deg", so a joint-angle band is NORMS.md's
# range of the mean widened by 5 deg each side (mean +- 1 SD, as NORMS.md's other ranges are).
# Timing within the cycle: NORMS.md gives no SD; a peak's band is NORMS.md's % of the cycle
# widened by 5 % each side (choice). Timing within stance (% of stance): NORMS.md's ~25 %, ~75 %
# and "mid stance" widened by 10 % each side, "early"/"late" stance read as its first/last 35 %
# (choices).
# `objective`: `allowed` (a calibration's gait objective may score it: pipeline/taga/calibration/gaitobjective.py)
# or `held_out` (never scored by a calibration; `make calibrate` refuses a free file whose gait
# objective names it): the first card's 19 checks, on which the human-card walker was calibrated,
# are allowed; every check the second revision added is held out, so that a walker meets it untaught.
# Statistics: `mean` over the analysed strides for the per-stride gait measures, `max` (the worst
# stride) for peaks, penetration and limits.
source: "choice: the first card and its second revision (checks); NORMS.md (human reference values); paths, widenings: choice"

checks:
  # ---- spatio-temporal ----------------------------------------------------------------------
  - id: speed
    label: speed
    value: spatiotemporal.speed.mean
    band: [1.0, 1.5]
    unit: m/s
    objective: allowed
    source: "NORMS.md Spatio-temporal (slow ~1.0, free speed ~1.3-1.4 m/s); project choice (the upper end, 1.5)"
  - id: cadence
    label: cadence
    value: spatiotemporal.cadence.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[90.0, 105.0], [100.0, 120.0]]}
    unit: steps/min
    objective: allowed
    source: "NORMS.md Spatio-temporal (90-105 slow, 100-120 free speed; rises with speed)"
  - id: stride_length
    label: stride length / body height
    value: spatiotemporal.stride_length_per_height.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[0.65, 0.70], [0.75, 0.85]]}
    unit: x height
    objective: allowed
    source: "NORMS.md Spatio-temporal (~0.65-0.7 x height slow, ~0.75-0.85 free speed; rises with speed)"
  - id: flight
    label: flight time per stride
    value: spatiotemporal.flight_time.max
    band: [0.0, 0.0]
    unit: s
    objective: allowed
    source: "NORMS.md Spatio-temporal (flight phase: none, ever)"
  - id: stance
    label: stance per foot
    value: stance.*.stance_pct.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[62.0, 65.0], [58.0, 62.0]]}
    unit: "% cycle"
    objective: allowed
    source: "NORMS.md Spatio-temporal (62-65 slow, 58-62 free speed)"
  - id: double_support
    label: double support (both periods)
    value: spatiotemporal.double_support_pct.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[24.0, 30.0], [20.0, 24.0]]}
    unit: "% cycle"
    objective: allowed
    source: "NORMS.md Spatio-temporal (24-30 slow, 20-24 free speed)"
  - id: recontacts
    label: re-contacts per stride (touchdowns not a step)
    value: steps.*.recontacts_per_stride.mean
    band: [0.0, 0.0]
    unit: per stride
    objective: held_out
    source: "NORMS.md Foot roll-over (one contact per stride: heel strike 0 to toe off ~60 %)"
  # ---- joint angles ---------------------------------------------------------------------------
  - id: hip_flexion_heel_strike
    label: hip flexion at heel strike
    value: kinematics.*.hip.at_heel_strike.mean
    band: [20.0, 35.0]
    unit: deg
    objective: allowed
    source: "NORMS.md joint angles (hip +25 to +30 at heel strike; SD about 5)"
  - id: hip_range
    label: hip range
    value: kinematics.*.hip.range.mean
    band: [35.0, 50.0]
    unit: deg
    objective: allowed
    source: "NORMS.md joint angles (hip range 40-45; SD about 5)"
  - id: hip_peak_flexion
    label: hip peak flexion
    value: kinematics.*.hip.max.mean
    band: [25.0, 40.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (hip peak flexion +30 to +35; SD about 5)"
  - id: hip_peak_flexion_timing
    label: hip peak flexion, when
    value: kinematics.*.hip.max_timing.mean
    band: [80.0, 95.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md joint angles (hip peak flexion at 85-90 %); +-5 %: choice"
  - id: hip_peak_extension
    label: hip peak extension (joint angle)
    value: kinematics.*.hip.min.mean
    band: [-20.0, -5.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (hip peak extension -10 to -15; SD about 5)"
  - id: hip_peak_extension_timing
    label: hip peak extension, when
    value: kinematics.*.hip.min_timing.mean
    band: [45.0, 60.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md joint angles (hip peak extension at 50-55 %); +-5 %: choice"
  - id: thigh_peak_extension_in_space
    label: thigh peak extension in space (from vertical)
    value: thigh_space.*.peak_extension.mean
    band: [-20.0, -5.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (hip peak extension -10 to -15 from the pelvis/trunk axis; SD about 5), the axis taken upright"
  - id: thigh_beyond_hip_limit
    label: thigh in space beyond its hip's passive limit
    value: thigh_space.*.beyond_limit_pct.mean
    band: [0.0, 5.0]
    unit: "% cycle"
    objective: held_out
    source: "project choice: the thigh in space against its hip's passive limit, < 5 % of the cycle as for the knee's stop"
  - id: knee_swing_peak
    label: knee swing peak flexion
    value: kinematics.*.knee.swing_peak.mean
    band: [55.0, 70.0]
    unit: deg
    objective: allowed
    source: "NORMS.md joint angles (knee swing peak 60-65 at 70-73 %; SD about 5)"
  - id: knee_swing_peak_timing
    label: knee swing peak, when
    value: kinematics.*.knee.swing_peak_at_pct.mean
    band: [65.0, 78.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md joint angles (knee swing peak at 70-73 %); +-5 %: choice"
  - id: knee_stance_peak
    label: knee stance peak flexion
    value: kinematics.*.knee.stance_peak.mean
    band: [10.0, 25.0]
    unit: deg
    objective: allowed
    source: "NORMS.md joint angles (knee loading-response peak 15-20 at 12-15 %; SD about 5)"
  - id: knee_extension_stop
    label: knee in its extension stop
    value: kinematics.*.knee.in_extension_stop_pct.mean
    band: [0.0, 5.0]
    unit: "% cycle"
    objective: allowed
    source: "project choice: < 5 % of the cycle"
  - id: ankle_range
    label: ankle range
    value: kinematics.*.ankle.range.mean
    band: [20.0, 35.0]
    unit: deg
    objective: allowed
    source: "NORMS.md joint angles (ankle range 25-30; SD about 5)"
  - id: ankle_peak_dorsiflexion
    label: ankle peak dorsiflexion
    value: kinematics.*.ankle.max.mean
    band: [3.0, 17.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (ankle peak dorsiflexion +8 to +12; SD about 5)"
  - id: ankle_peak_dorsiflexion_timing
    label: ankle peak dorsiflexion, when
    value: kinematics.*.ankle.max_timing.mean
    band: [40.0, 55.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md joint angles (ankle peak dorsiflexion at 45-50 %); +-5 %: choice"
  - id: ankle_peak_plantarflexion
    label: ankle peak plantarflexion
    value: kinematics.*.ankle.min.mean
    band: [-25.0, -10.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (ankle peak plantarflexion -15 to -20; SD about 5)"
  - id: ankle_peak_plantarflexion_timing
    label: ankle peak plantarflexion, when
    value: kinematics.*.ankle.min_timing.mean
    band: [55.0, 70.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md joint angles (ankle peak plantarflexion at 60-65 %); +-5 %: choice"
  - id: trunk_pitch_range
    label: trunk pitch range
    value: trunk.pitch_range.mean
    band: [2.0, 5.0]
    unit: deg
    objective: held_out
    source: "NORMS.md joint angles (trunk (HAT pitch) oscillates 2-5 deg peak to peak)"
  # ---- foot roll-over -------------------------------------------------------------------------
  - id: heel_strike_first
    label: heel strike first
    value: rollover.heel_strike_first_pct
    band: [95.0, 100.0]
    unit: "% touchdowns"
    objective: allowed
    source: "NORMS.md Foot roll-over (heel strike at 0 %); project choice (the lower end, 95)"
  - id: heel_loaded
    label: heel loaded, share of stance
    value: rollover.*.heel_loaded_pct_of_stance.mean
    band: [45.0, 100.0]
    unit: "% stance"
    objective: allowed
    source: "NORMS.md Foot roll-over (heel loaded until heel off, about half of stance or more; 45 for 'about half': choice)"
  - id: heel_off
    label: heel off
    value: rollover.*.heel_off_pct.mean
    band: [30.0, 40.0]
    unit: "% cycle"
    objective: held_out
    source: "NORMS.md Foot roll-over (heel off 30-40 %)"
  - id: swing_clearance
    label: swing-foot clearance (lowest point, mid swing)
    value: clearance.*.mid_swing_min.mean
    band: [0.005, 0.05]
    unit: m
    objective: held_out
    source: "choice: NORMS.md gives no value (Foot roll-over: the foot is off the ground from toe off to heel strike); 0.5-5 cm over the middle half of swing"
  # ---- ground reaction force ------------------------------------------------------------------
  - id: vertical_force
    label: peak vertical force per foot (20 ms mean)
    value: grf.*.vertical_peak_avg.max
    band_by_speed: {speeds: [1.0, 1.35], bands: [[1.0, 1.1], [1.1, 1.2]]}
    unit: BW
    objective: allowed
    source: "NORMS.md Centre of mass and ground reaction force (humps ~1.1-1.2 BW, toward ~1.05 when slow; +-0.05: choice): the highest hump is the peak"
  - id: vertical_first_hump
    label: vertical force, first hump
    value: grf.*.stance_shape.first_peak.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[1.0, 1.1], [1.1, 1.2]]}
    unit: BW
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (two humps ~1.1-1.2 BW, toward ~1.05 when slow; +-0.05: choice)"
  - id: vertical_first_hump_timing
    label: vertical force, first hump, when
    value: grf.*.stance_shape.first_peak_at_pct.mean
    band: [15.0, 35.0]
    unit: "% stance"
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (humps at ~25 % of stance); +-10 %: choice"
  - id: vertical_trough
    label: vertical force, trough between the humps
    value: grf.*.stance_shape.trough.mean
    band: [0.7, 0.85]
    unit: BW
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (a ~0.7-0.85 BW trough at mid stance)"
  - id: vertical_trough_timing
    label: vertical force, trough, when
    value: grf.*.stance_shape.trough_at_pct.mean
    band: [40.0, 60.0]
    unit: "% stance"
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (trough at mid stance); +-10 %: choice"
  - id: vertical_second_hump
    label: vertical force, second hump
    value: grf.*.stance_shape.second_peak.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[1.0, 1.1], [1.1, 1.2]]}
    unit: BW
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (two humps ~1.1-1.2 BW, toward ~1.05 when slow; +-0.05: choice)"
  - id: vertical_second_hump_timing
    label: vertical force, second hump, when
    value: grf.*.stance_shape.second_peak_at_pct.mean
    band: [65.0, 85.0]
    unit: "% stance"
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (humps at ~75 % of stance); +-10 %: choice"
  - id: braking_peak
    label: fore-aft force, braking peak
    value: grf.*.stance_shape.braking_peak.mean
    band: [-0.2, -0.15]
    unit: BW
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (braking peak ~0.15-0.2 BW in early stance)"
  - id: braking_peak_timing
    label: fore-aft force, braking peak, when
    value: grf.*.stance_shape.braking_peak_at_pct.mean
    band: [0.0, 35.0]
    unit: "% stance"
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (braking in early stance: its first 35 %, choice)"
  - id: propulsive_peak
    label: fore-aft force, propulsive peak
    value: grf.*.stance_shape.propulsive_peak.mean
    band: [0.15, 0.25]
    unit: BW
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (propulsive peak ~0.2 BW in late stance; +-0.05: choice)"
  - id: propulsive_peak_timing
    label: fore-aft force, propulsive peak, when
    value: grf.*.stance_shape.propulsive_peak_at_pct.mean
    band: [65.0, 100.0]
    unit: "% stance"
    objective: held_out
    source: "NORMS.md Centre of mass and ground reaction force (propulsion in late stance: its last 35 %, choice)"
  - id: com_excursion
    label: centre of mass vertical excursion
    value: com.vertical_excursion.mean
    band_by_speed: {speeds: [1.0, 1.35], bands: [[0.025, 0.035], [0.04, 0.05]]}
    unit: m
    objective: held_out
    source: "NORMS.md Centre of mass (~3 cm slow, 4-5 cm free speed; ~3 as 2.5-3.5: choice)"
  # ---- ground, torques, energy ----------------------------------------------------------------
  - id: penetration
    label: ground penetration (deepest contact point)
    value: penetration.max_depth
    band: [0.0, 0.015]
    unit: m
    objective: allowed
    source: "project choice: <= 1.5 cm"
  - id: passive_limit_share
    label: passive-limit torque RMS / joint torque RMS
    value: torques.*.passive_share
    band: [0.0, 0.10]
    unit: fraction
    objective: allowed
    source: "project choice; METHODS.md (a penalty on joint-limit torques gives natural gaits)"
  - id: peak_joint_torque
    label: peak joint torque per kg
    value: torques_summary.peak_per_kg
    band: [0.5, 3.0]
    unit: N m/kg
    objective: allowed
    source: "NORMS.md Joint moments (peaks 0.5-1.6 N m/kg: 0.5 the smallest); project choice (the upper end, 3.0)"
  - id: cost_of_transport
    label: mechanical cost of transport
    value: energetics.cost_of_transport.mean
    band: [0.025, 0.10]
    unit: "-"
    objective: allowed
    source: "NORMS.md Joint moments and energy (mechanical ~0.05 for humans, Collins et al. 2005; a factor 2 either side: choice)"

# Human key points drawn on the joint-angle plots: means of NORMS.md's table "Sagittal joint
# angles at key points of the cycle" (SD about 5 deg). `pct`: range of the gait cycle (%),
# `deg`: range of the angle. Where NORMS.md gives "about 0" or "~0" the box is +-2.5 deg
# (choice, half the stated SD); a single % is drawn as +-1 %.
keypoints:
  source: "NORMS.md, Sagittal joint angles at key points of the cycle (Winter 2009; Perry and Burnfield 2010; Kadaba et al. 1990); 'about 0' drawn +-2.5 deg: choice"
  hip:
    - {label: heel strike, pct: [0, 0], deg: [25, 30]}
    - {label: peak extension, pct: [50, 55], deg: [-15, -10]}
    - {label: toe off, pct: [60, 60], deg: [-2.5, 2.5]}
    - {label: peak flexion, pct: [85, 90], deg: [30, 35]}
  knee:
    - {label: heel strike, pct: [0, 0], deg: [0, 5]}
    - {label: loading peak, pct: [12, 15], deg: [15, 20]}
    - {label: near extension, pct: [40, 40], deg: [3, 5]}
    - {label: toe off, pct: [60, 60], deg: [35, 40]}
    - {label: swing peak, pct: [70, 73], deg: [60, 65]}
    - {label: late swing, pct: [97, 97], deg: [0, 5]}
  ankle:
    - {label: heel strike, pct: [0, 0], deg: [-2.5, 2.5]}
    - {label: foot lowered, pct: [5, 8], deg: [-8, -5]}
    - {label: peak dorsiflexion, pct: [45, 50], deg: [8, 12]}
    - {label: peak plantarflexion, pct: [60, 65], deg: [-20, -15]}
    - {label: mid and late swing, pct: [75, 100], deg: [-2.5, 2.5]}

# Human ground reaction force under one foot (NORMS.md), in % of the cycle with stance taken as
# 0-60 % (NORMS.md: toe off ~60 %): vertical humps at ~25 % and ~75 % of stance (15 %, 45 % of
# the cycle), trough at mid stance (30 %); horizontal braking early, propulsion late in stance.
grf_keypoints:
  source: "NORMS.md, Centre of mass and ground reaction force (Winter 2009); stance as 0-60 % of the cycle and +-3 % around each point: choice"
  vertical:
    - {label: first hump, pct: [12, 18], bw: [1.1, 1.2]}
    - {label: trough, pct: [27, 33], bw: [0.7, 0.85]}
    - {label: second hump, pct: [42, 48], bw: [1.1, 1.2]}
  horizontal:
    - {label: braking peak, pct: [5, 12], bw: [-0.2, -0.15]}
    - {label: propulsive peak, pct: [45, 55], bw: [0.18, 0.22]}
