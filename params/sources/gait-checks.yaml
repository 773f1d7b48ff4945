# The gait card's checks and human reference bands (read by pipeline/taga/gait.py).
# Checks: issue 12 item 2, the bands a run must meet to walk like a person; each names where its
# band comes from (NORMS.md: params/sources/NORMS.md, the textbook values of human walking).
# `value` is a dotted path into gait.json (`*` matches every key at that level, e.g. each foot or
# each joint; the check passes when every matched value is inside the band). `band: [lo, hi]`
# is inclusive, null for an open end. Statistics: `mean` over the analysed strides for the
# per-stride gait measures, `max` (the worst stride) for peaks, penetration and limits.
source: "issue 12 item 2 (bands); NORMS.md (human reference values); paths: choice"

checks:
  - id: speed
    label: speed
    value: spatiotemporal.speed.mean
    band: [1.0, 1.5]
    unit: m/s
    source: "issue 12 item 2; NORMS.md Spatio-temporal (slow ~1.0, free speed ~1.3-1.4 m/s)"
  - id: cadence
    label: cadence
    value: spatiotemporal.cadence.mean
    band: [90.0, 125.0]
    unit: steps/min
    source: "issue 12 item 2; NORMS.md Spatio-temporal (90-105 slow, 100-120 free speed)"
  - id: stride_length
    label: stride length / body height
    value: spatiotemporal.stride_length_per_height.mean
    band: [0.6, null]
    unit: x height
    source: "issue 12 item 2; NORMS.md Spatio-temporal (~0.65-0.7 x height slow)"
  - id: flight
    label: flight time per stride
    value: spatiotemporal.flight_time.max
    band: [0.0, 0.0]
    unit: s
    source: "issue 12 item 2 (no flight); NORMS.md Spatio-temporal (flight phase: none, ever)"
  - id: stance
    label: stance per foot
    value: stance.*.stance_pct.mean
    band: [57.0, 67.0]
    unit: "% cycle"
    source: "issue 12 item 2; NORMS.md Spatio-temporal (62-65 slow, 58-62 free speed)"
  - id: double_support
    label: double support (both periods)
    value: spatiotemporal.double_support_pct.mean
    band: [14.0, 30.0]
    unit: "% cycle"
    source: "issue 12 item 2; NORMS.md Spatio-temporal (24-30 slow, 20-24 free speed)"
  - id: hip_flexion_heel_strike
    label: hip flexion at heel strike
    value: kinematics.*.hip.at_heel_strike.mean
    band: [15.0, null]
    unit: deg
    source: "issue 12 item 2; NORMS.md joint angles (hip +25 to +30 at heel strike)"
  - id: hip_range
    label: hip range
    value: kinematics.*.hip.range.mean
    band: [30.0, null]
    unit: deg
    source: "issue 12 item 2; NORMS.md joint angles (hip range 40-45)"
  - id: knee_swing_peak
    label: knee swing peak flexion
    value: kinematics.*.knee.swing_peak.mean
    band: [45.0, null]
    unit: deg
    source: "issue 12 item 2; NORMS.md joint angles (knee swing peak 60-65 at 70-73 %)"
  - id: knee_stance_peak
    label: knee stance peak flexion
    value: kinematics.*.knee.stance_peak.mean
    band: [5.0, 25.0]
    unit: deg
    source: "issue 12 item 2; NORMS.md joint angles (knee loading-response peak 15-20 at 12-15 %)"
  - id: knee_extension_stop
    label: knee in its extension stop
    value: kinematics.*.knee.in_extension_stop_pct.mean
    band: [null, 5.0]
    unit: "% cycle"
    source: "issue 12 item 2 (< 5 % of the cycle)"
  - id: ankle_range
    label: ankle range
    value: kinematics.*.ankle.range.mean
    band: [20.0, 40.0]
    unit: deg
    source: "issue 12 item 2; NORMS.md joint angles (ankle range 25-30)"
  - id: heel_strike_first
    label: heel strike first
    value: rollover.heel_strike_first_pct
    band: [95.0, null]
    unit: "% touchdowns"
    source: "issue 12 item 2; NORMS.md Foot roll-over (heel strike at 0 %)"
  - id: heel_loaded
    label: heel loaded, share of stance
    value: rollover.*.heel_loaded_pct_of_stance.mean
    band: [30.0, null]
    unit: "% stance"
    source: "issue 12 item 2; NORMS.md Foot roll-over (heel loaded until heel off, about half of stance or more)"
  - id: vertical_force
    label: peak vertical force per foot (20 ms mean)
    value: grf.*.vertical_peak_avg.max
    band: [null, 1.6]
    unit: BW
    source: "issue 12 item 2; NORMS.md Centre of mass and ground reaction force (humps ~1.1-1.2 BW)"
  - id: penetration
    label: ground penetration (deepest contact point)
    value: penetration.max_depth
    band: [null, 0.015]
    unit: m
    source: "issue 12 item 2 (<= 1.5 cm)"
  - id: passive_limit_share
    label: passive-limit torque RMS / joint torque RMS
    value: torques.*.passive_share
    band: [null, 0.10]
    unit: fraction
    source: "issue 12 item 2; METHODS.md (a penalty on joint-limit torques gives natural gaits)"
  - id: peak_joint_torque
    label: peak joint torque per kg
    value: torques_summary.peak_per_kg
    band: [null, 3.0]
    unit: N m/kg
    source: "issue 12 item 2; NORMS.md Joint moments (peaks 0.5-1.6 N m/kg)"
  - id: cost_of_transport
    label: mechanical cost of transport
    value: energetics.cost_of_transport.mean
    band: [null, 0.25]
    unit: "-"
    source: "issue 12 item 2; NORMS.md Joint moments and energy (mechanical ~0.05 for humans, Collins et al. 2005)"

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
