# Small configuration for CI and for the notebooks executed under pytest/nbval.
resolution: test

figures:
  ch02:
    n_points: 60
  ch03:
    n_branch: 40         # points per H(Q_M), W(Q_M) curve (figs 3.7, 3.10-3.12)
    n_profile: 101        # points of a velocity profile across the channel
    nz: 20               # points through the depth in the u(y, z) sections (figs 3.7, 3.13)
    Q_max_sand: 200.0     # right end of the sand flux axes [g/s]
    Q_max_glass: 60.0     # right end of the glass flux axes [g/s]
  ch05:
    max_wavelength_m: 3.3
    family_members: 5
    fig5_8_members: 8
    profile_points: 80
    n_points: 120
    phase_nf: 12
    phase_nA: 12
    phase_fmax_hz: 5.0
    viscous_steps: 4
    viscous_wavelength_m: 0.1

ch02:
  simulations:
    defaults: {h0: 0.01, L: 1.0, x_dam: 0.5, nx: 200, h_dry: 1.0e-8}
    runs:
      ritter: {t_end: 0.5, output_times: [0.1, 0.25, 0.5]}

ch03:
  simulations:
    # the inflow circle (R = 2.5 cm) needs max(dx, dy) <= R/2, i.e. nx >= 200 and ny >= 24 on 2.5 m x 0.3 m
    # (run mangeney2007 keeps its own grid of config/config.yaml, 220 x 100)
    defaults: {material: sand, zeta_deg: 32.0, Lx: 2.5, Ly: 0.3, nx: 200, ny: 30}

# chapter 4: three fluxes of the sweep on half the thesis grid (at nr = 1000 fluxes
# Q <= 19 cm^3/s get a spurious Fr < beta* in the first cells behind the gate, see
# chapters/04_fingering_cone.py; config/config.yaml uses the thesis's nr = 2000)
ch04:
  simulations:
    defaults: {material: glass_cone, R_gate: 0.085, Lr: 0.5084, Fr_gate: 1.0, nr: 1000, t_end: 60.0, stop_after_crit: 0.0}
    runs:
      q37: {Q_cm3s: 37, t_end: 14.0, stop_after_crit: null, output_times: [1, 4, 8, 12, 14]}
      rcrit_q22: {Q_cm3s: 22}
      rcrit_q28: {Q_cm3s: 28}
      rcrit_q37: {Q_cm3s: 37}
      meas_q11_93: {Q_cm3s: 11.93, nr: 2000}   # a low flux needs the thesis grid (gate)
      meas_q35_16: {Q_cm3s: 35.16}
  simulations_cone2d:   # one tiny 2-D run (seconds): dr = 4 mm, 64 azimuthal cells, 2 s
    defaults: {material: glass_cone, R_gate: 0.085, Lr: 0.5084, nr: 127, ntheta: 64, t_end: 2.0,
               perturbation: 0.02, perturbation_modes: 8, seed: 0, output_times: [1, 2]}
    runs:
      q37: {Q_cm3s: 37, output_times: [1, 2]}   # (config/config.yaml lists output times up to 30 s)

ch05:
  simulations:
    # complete run definitions (the notebooks read this file alone): 1000 cells on 5 m (dx = 5 mm;
    # random perturbation up to 1.5 Hz so that u0/f spans >= 20 cells), short runs: the waves have
    # formed by 20 s, the tracer phase is brief
    defaults: {phi0: 0.8, A: 0.1, h0: 0.002, nu: 0.001, Lx: 5.0, nx: 1000, delta_rel: 0.01,
               perturbation: sine, frequency: 2.0, random_modes: 16, random_fmin: 0.5, random_fmax: 1.5,
               random_seed: 1}
    runs:
      a01: &a01 {A: 0.1, t_end: 20.6, output_times: [20.0, 20.3, 20.6], tracer_t: 20.0, tracer_front_x: 2.5,
            tracer_x: [-0.06, -0.01], spacetime_start: 19.0, spacetime_every: 0.02, spacetime_x: [3.5, 5.0]}
      a05: &a05 {A: 0.5, t_end: 20.6, output_times: [20.0, 20.3, 20.6], tracer_t: 20.0, tracer_front_x: 2.5,
            tracer_x: [-0.06, -0.01], spacetime_start: 19.0, spacetime_every: 0.02, spacetime_x: [3.5, 5.0]}
      random_phi08: &random_phi08 {phi0: 0.8, perturbation: random, t_end: 24.0, output_times: [20.0, 24.0], tracer_t: 20.0,
                     tracer_x: [0.2, 0.4], spacetime_start: 20.0, spacetime_every: 0.05, spacetime_x: [1.0, 3.5],
                     probes: [3.25]}
      random_phi04: &random_phi04 {phi0: 0.4, perturbation: random, t_end: 24.0, output_times: [20.0, 24.0], tracer_t: 20.0,
                     tracer_x: [0.2, 0.4], spacetime_start: 20.0, spacetime_every: 0.05, spacetime_x: [1.0, 3.5],
                     probes: [3.25]}
      # the local-coupling twins (issue 14; config/config.yaml)
      a01_local: {<<: *a01, coupling: local}
      a05_local: {<<: *a05, coupling: local}
      random_phi08_local: {<<: *random_phi08, coupling: local}
      random_phi04_local: {<<: *random_phi04, coupling: local}
