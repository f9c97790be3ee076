# Default configuration: every figure and table at a resolution that finishes
# on a laptop (2 cores).  `snakemake --configfile config/paper.yaml` overrides
# these values with the thesis's own resolution; config/test.yaml is the small
# configuration used by CI and by the notebooks under pytest.
resolution: default
# seconds one cell of a chapter notebook may take when the workflow renders it (rule notebook)
notebook_cell_timeout_s: 1800

figures:
  ch02:
    n_points: 400        # points per curve in the chapter-2 illustrations
  ch03:
    n_branch: 200         # points per H(Q_M), W(Q_M) curve (figs 3.7, 3.10-3.12)
    n_profile: 401        # points of a velocity profile across the channel
    nz: 60               # points through the depth in the u(y, z) sections (figs 3.7, 3.13)
    Q_max_sand: 200.0     # right end of the sand flux axes [g/s]
    Q_max_glass: 60.0     # right end of the glass flux axes [g/s]
  ch05:
    max_wavelength_m: 3.3    # families cut at this wavelength (the experimental chute length)
    family_members: 8        # members drawn in fig 5.7
    fig5_8_members: 30       # members per curve in fig 5.8
    profile_points: 300      # points per wave profile
    n_points: 600            # points per curve in fig 5.9
    phase_nf: 60             # fig 5.11 frequency samples
    phase_nA: 80             # fig 5.11 shear samples
    phase_fmax_hz: 5.0
    viscous_steps: 8         # continuation steps of fig 5.16
    viscous_wavelength_m: 0.3

# Chapter 2 verification of the shared solver (fig. ch02/fig2_ritter_dambreak): the frictionless
# dam break of thesislib.models.dambreak (any DamBreakParams field), results/ch02/dambreak/<run>.nc.
# Under a second; h_dry = 1e-8 m: the thesis's 1e-5 m is 1e-3 h0 here and holds the front back.
ch02:
  simulations:
    defaults: {h0: 0.01, L: 1.0, x_dam: 0.5, nx: 400, h_dry: 1.0e-8}
    runs:
      ritter: {t_end: 0.5, output_times: [0.1, 0.25, 0.5]}

# Chapter 3 time-dependent simulations (figs 3.14-3.19, section 4.5): one
# Snakemake job each, results/ch03/avalanche2d/<run>.nc.  Any field of
# thesislib.models.avalanche2d.Avalanche2DParams may be set; `dt_max: 1.0e-4`
# restores the thesis's time-step cap; `held_face: false` / `slow_face: false` switch off the face
# rules of thesislib.numerics.core.face_speeds (both on by default; both off = standard KT speeds,
# the thesis's scheme; see the scheme study below).  Default grid: 250 x 75 (dx = 1 cm,
# dy = 4 mm); the thesis used 1000 x 300 (config/paper.yaml).
ch03:
  simulations:
    defaults: {material: sand, zeta_deg: 32.0, Lx: 2.5, Ly: 0.3, nx: 250, ny: 75}
    runs:
      qm85:
        schedule_gs: [[0, 85], [100, 0]]
        t_end: 110.0
        output_times: [20, 31, 41, 51, 61, 71, 80, 81, 91, 100, 105, 105.3, 110]
        probes: [[1.75, 0.0]]
      flux_change:
        schedule_gs: [[0, 85], [100, 70], [150, 100]]
        t_end: 200.0
        output_times: [100, 105.5, 150, 155, 200]
        probes: [[1.75, 0.0]]
      qm16:
        schedule_gs: [[0, 16]]
        t_end: 300.0
        # fields of figs 3.17/3.18 (125.5, 127.3, 250 s), and every 0.5 s over
        # 200-240 s for the space-time inset of fig. 3.19 (h along y = 0)
        output_times: [125.5, 127.3, 250, 300,
                       200, 200.5, 201, 201.5, 202, 202.5, 203, 203.5, 204, 204.5, 205, 205.5, 206, 206.5, 207, 207.5, 208,
                       208.5, 209, 209.5, 210, 210.5, 211, 211.5, 212, 212.5, 213, 213.5, 214, 214.5, 215, 215.5, 216,
                       216.5, 217, 217.5, 218, 218.5, 219, 219.5, 220, 220.5, 221, 221.5, 222, 222.5, 223, 223.5, 224,
                       224.5, 225, 225.5, 226, 226.5, 227, 227.5, 228, 228.5, 229, 229.5, 230, 230.5, 231, 231.5, 232,
                       232.5, 233, 233.5, 234, 234.5, 235, 235.5, 236, 236.5, 237, 237.5, 238, 238.5, 239, 239.5, 240]
        probes: [[1.25, 0.0]]
      mangeney2007:
        material: glass_mangeney2007
        zeta_deg: 25.0
        viscous: false
        Lx: 2.2
        Ly: 0.2
        nx: 220
        ny: 100
        schedule_gs: [[0, 12]]
        t_end: 145.0
        output_times: [60, 100, 145]
        probes: [[1.5, 0.0]]
  # The face-rule scheme study (numerics.core.face_speeds; chapter-3 notebook, scheme study): run
  # ss_<base>_<scheme>_<grid> is the base run above with the overrides of `base:`, the switches of
  # the scheme and the grid of `grid_sizes:` (results/ch03/avalanche2d/ss_*.nc, table
  # ch03/scheme_study).  `grids:` lists what the workflow runs: nothing here; the overlays
  # config/scheme_study_default.yaml (250 x 75, 8 runs, 4-5 min each on one thread),
  # config/scheme_study_2x.yaml (500 x 150, 6 runs; measured on 2 threads of a 2-core machine:
  # 13 min per qm16 run, 9 min per qm85 run) and config/scheme_study_thesis.yaml (1000 x 300;
  # measured on 2 threads: 28-48 min per qm16 run alone, 33 min for qm85 with the standard KT speeds
  # alone and 56 min with both rules, partly beside other jobs; all made).
  scheme_study:
    schemes:
      rules: {held_face: true, slow_face: true}      # both rules: the default scheme
      slowoff: {held_face: true, slow_face: false}   # held-face rule only
      heldoff: {held_face: false, slow_face: true}   # slow-face rule only
      kt: {held_face: false, slow_face: false}       # the standard KT local speeds (the thesis's scheme)
    base:
      qm16: {t_end: 200.0, output_times: [100, 150, 200]}    # period, deposit, crest over 100-200 s
      qm85: {output_times: [91, 100, 105, 110]}              # channel at 91 s, deposit and creep at 110 s
    grid_sizes: {default: [250, 75], 2x: [500, 150], thesis: [1000, 300]}
    # The study's runs are not part of the default workflow (8 runs, about 25 more minutes on 2 cores):
    # its tables read the committed summaries reproduced/scheme_study/ where the results are absent.
    # `--configfile config/scheme_study_default.yaml` runs the default grid, config/scheme_study_2x.yaml
    # adds 500 x 150, config/scheme_study_thesis.yaml the thesis grid.
    grids: {}
    # the 1-D analogue of qm16 (table ch03/face_rules_1d): every scheme on each dx [mm] (~25 min on one
    # core), when `line_dx_mm:` is set (config/scheme_study_default.yaml); without it the table is the
    # committed summary reproduced/scheme_study/ch03_face_rules_1d.csv (remade by `thesislib summarise
    # face_rules_1d --out reproduced/scheme_study/ch03_face_rules_1d.csv --config config/config.yaml
    # config/scheme_study_default.yaml`, which runs them)

# Chapter 4 axisymmetric cone runs (figs 4.7, 4.8): one Snakemake job each,
# results/ch04/cone/<run>.nc.  Any field of thesislib.models.cone.ConeParams may
# be set (Q_cm3s in cm^3/s, lengths in m; `dt_max: 1.0e-4` restores the thesis's
# time-step cap).  nr counts cells over the whole cone L_r = 508.4 mm as in the
# thesis (2000 there); the stored grid starts at the gate.  The default is the
# thesis grid too: with nr = 1000 the thin gate flow at Q <= 19 cm^3/s puts a
# spurious Fr < beta* in the first cells behind the gate, and r_crit(Q = 10) is
# the same to 0.1 mm at nr = 2000, 3000 and 4000 (a run takes 2-8 s).
# The sweep runs rcrit_q* stop when the minimum Froude number reaches beta*.
ch04:
  simulations:
    defaults: {material: glass_cone, R_gate: 0.085, Lr: 0.5084, Fr_gate: 1.0, nr: 2000, t_end: 60.0, stop_after_crit: 0.0}
    runs:
      q37: {Q_cm3s: 37, t_end: 20.0, stop_after_crit: null, output_times: [1, 2, 4, 6, 8, 10, 12, 14, 16, 20]}
      rcrit_q10: {Q_cm3s: 10}
      rcrit_q11: {Q_cm3s: 11}
      rcrit_q12: {Q_cm3s: 12}
      rcrit_q13: {Q_cm3s: 13}
      rcrit_q14: {Q_cm3s: 14}
      rcrit_q15: {Q_cm3s: 15}
      rcrit_q16: {Q_cm3s: 16}
      rcrit_q17: {Q_cm3s: 17}
      rcrit_q18: {Q_cm3s: 18}
      rcrit_q19: {Q_cm3s: 19}
      rcrit_q20: {Q_cm3s: 20}
      rcrit_q21: {Q_cm3s: 21}
      rcrit_q22: {Q_cm3s: 22}
      rcrit_q23: {Q_cm3s: 23}
      rcrit_q24: {Q_cm3s: 24}
      rcrit_q25: {Q_cm3s: 25}
      rcrit_q26: {Q_cm3s: 26}
      rcrit_q27: {Q_cm3s: 27}
      rcrit_q28: {Q_cm3s: 28}
      rcrit_q29: {Q_cm3s: 29}
      rcrit_q30: {Q_cm3s: 30}
      rcrit_q31: {Q_cm3s: 31}
      rcrit_q32: {Q_cm3s: 32}
      rcrit_q33: {Q_cm3s: 33}
      rcrit_q34: {Q_cm3s: 34}
      rcrit_q35: {Q_cm3s: 35}
      rcrit_q36: {Q_cm3s: 36}
      rcrit_q37: {Q_cm3s: 37}
      # the two fluxes whose critical radius the text quotes (fig. 4.5: 172.2 and 302.7 mm)
      meas_q11_93: {Q_cm3s: 11.93}
      meas_q35_16: {Q_cm3s: 35.16}
  # Beyond the thesis: the 2-D flow on the developed cone (thesislib.models.cone2d), results
  # results/ch04/cone2d/<run>.nc.  Coarse grid: dr = 2 mm (nr = 254 over L_r), 256 azimuthal cells
  # (r dtheta = 1.8 mm at the gate, 5.5 mm at the rim); gate on the steady solution, thickness
  # perturbed by 2 % in 32 random-phase modes (seed 0).  One job per run, one core each.
  simulations_cone2d:
    defaults: {material: glass_cone, R_gate: 0.085, Lr: 0.5084, nr: 254, ntheta: 256, t_end: 30.0,
               perturbation: 0.02, perturbation_modes: 32, seed: 0, gate_state: steady,
               output_times: [2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30]}
    runs:
      q15: {Q_cm3s: 15}
      q22: {Q_cm3s: 22}
      q29: {Q_cm3s: 29}
      q37: {Q_cm3s: 37, output_times: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
                                       21, 22, 23, 24, 25, 26, 27, 28, 29, 30]}
  # The study of these runs (table ch04/cone2d_study): each base run of `study:` again with each listed
  # variant's overrides, as run cs_<base>_<variant>.  Not part of the default workflow (about two hours on
  # one core, the three fine-grid runs most of it): the table reads the committed summary
  # reproduced/cone2d_study/ch04_cone2d_study.csv where the results are absent;
  #   snakemake reproduced/cone2d_study/ch04_cone2d_study.csv --cores all --configfile config/cone2d_study.yaml
  # makes the runs and that summary.
  cone2d_study:
    variants:
      coarse: {nr: 127, ntheta: 128}           # half the grid in both directions (dr = 4 mm)
      fine: {nr: 508, ntheta: 512}             # twice the grid (dr = 1 mm, r dtheta = 0.9-2.7 mm)
      a005: {perturbation: 0.005}              # gate amplitude 0.5 % (reference 2 %)
      a10: {perturbation: 0.10}
      a30: {perturbation: 0.30}
      modes8: {perturbation_modes: 8}          # long waves only (reference 32 modes)
      seed1: {seed: 1}                         # other random phases
      long: {t_end: 90.0, output_times: [10, 20, 30, 45, 60, 75, 90]}   # three times as long
      # the large gate perturbation (30 %), the one that breaks the front: its grid, seed and length
      a30coarse: {perturbation: 0.30, nr: 127, ntheta: 128}
      a30fine: {perturbation: 0.30, nr: 508, ntheta: 512}
      a30seed1: {perturbation: 0.30, seed: 1}
      a30long: {perturbation: 0.30, t_end: 90.0, output_times: [10, 20, 30, 45, 60, 75, 90]}
      # and with modes up to k = 96 (wavelength 23 mm at r = 400 mm, the spacing of (4.4)-(4.6)) on the fine grid
      a30m96fine: {perturbation: 0.30, perturbation_modes: 96, nr: 508, ntheta: 512}
    study: {}

# Chapter 5 section 6: 1-D bidisperse roll-wave runs (figs 5.12-5.15), one Snakemake job each,
# results/ch05/rollwaves1d/<run>.nc.  Any field of thesislib.models.rollwaves1d.RollWaves1DParams
# may be set (SI units).  Default grid: 5000 cells on 5 m (dx = 1 mm, 270 cells per 2 Hz wave;
# at t = 20 s the last wave's wavelength is within 0.2 % and its amplitude within 1.6 % of the
# dx = 0.5 mm run, its front within 5 mm); the thesis used 50 000
# cells (config/paper.yaml).  nu = 0.001 m^1.5/s as stated in the thesis for these runs.
ch05:
  simulations:
    defaults: {phi0: 0.8, A: 0.1, h0: 0.002, nu: 0.001, Lx: 5.0, nx: 5000, delta_rel: 0.01,
               perturbation: sine, frequency: 2.0, random_modes: 16, random_fmin: 0.5, random_fmax: 3.0,
               random_seed: 1}
    runs:
      # periodic inflow, f = 2 Hz: fig 5.12 at t = 20 s; tracer region / surface particles from
      # t = 20 s (fig 5.13), 5 cm long and ending 1 cm behind the first wave front past x = 2.5 m
      a01: &a01
        A: 0.1
        t_end: 22.0
        output_times: [20.0, 20.6, 21.2, 21.8]
        tracer_t: 20.0
        tracer_front_x: 2.5
        tracer_x: [-0.06, -0.01]
        spacetime_start: 18.0
        spacetime_every: 0.02
        spacetime_x: [3.5, 5.0]
      a05: &a05
        A: 0.5
        t_end: 22.0
        output_times: [20.0, 20.6, 21.2, 21.8]
        tracer_t: 20.0
        tracer_front_x: 2.5
        tracer_x: [-0.06, -0.01]
        spacetime_start: 18.0
        spacetime_every: 0.02
        spacetime_x: [3.5, 5.0]
      # pseudo-random inflow, A = 0.1 (figs 5.14, 5.15): tracer region 0.2 < x < 0.4 m from t = 20 s
      random_phi08: &random_phi08
        phi0: 0.8
        perturbation: random
        t_end: 32.0
        output_times: [20.0, 32.0]
        tracer_t: 20.0
        tracer_x: [0.2, 0.4]
        spacetime_start: 20.0
        spacetime_every: 0.05
        spacetime_x: [1.0, 3.5]
        probes: [3.25]
      random_phi04: &random_phi04
        phi0: 0.4
        perturbation: random
        t_end: 42.0
        output_times: [20.0, 42.0]
        tracer_t: 20.0
        tracer_x: [0.2, 0.4]
        spacetime_start: 20.0
        spacetime_every: 0.05
        spacetime_x: [1.0, 3.5]
        probes: [3.25]
      # beyond the thesis (issue 14): the same four runs with the friction and flow-rule parameters
      # (3.14)-(3.17) of the local concentration phi(x, t) instead of phi0 ("fully coupled", ch. 5
      # section 7); the four above are the thesis's effectively monodisperse model (coupling: effective)
      a01_local: {<<: *a01, coupling: local}
      a05_local: {<<: *a05, coupling: local}
      random_phi08_local: {<<: *random_phi08, coupling: local}
      random_phi04_local: {<<: *random_phi04, coupling: local}
