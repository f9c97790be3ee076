# The thesis's own resolution (use with `snakemake --configfile config/paper.yaml`).
resolution: paper
# the chapter-3 notebook continues the thesis-grid qm85 deposit for 12 s at two time-step caps (its creep
# check, about 50 000 steps on 1000 x 300): it ran past the default 1800 s per cell on 2 cores (2026-12-25)
notebook_cell_timeout_s: 7200

figures:
  ch02:
    n_points: 2000
  ch03:
    n_branch: 1000         # points per H(Q_M), W(Q_M) curve (figs 3.7, 3.10-3.12)
    n_profile: 2001        # points of a velocity profile across the channel
    nz: 200               # points through the depth in the u(y, z) sections (figs 3.7, 3.13)
    Q_max_sand: 200.0     # right end of the sand flux axes [g/s]
    Q_max_glass: 60.0     # right end of the glass flux axes [g/s]
  ch05:
    max_wavelength_m: 3.3
    family_members: 8
    fig5_8_members: 80
    profile_points: 1000
    n_points: 2000
    phase_nf: 200
    phase_nA: 200
    phase_fmax_hz: 5.0
    viscous_steps: 16
    viscous_wavelength_m: 0.3

ch03:
  simulations:
    defaults: {material: sand, zeta_deg: 32.0, Lx: 2.5, Ly: 0.3, nx: 1000, ny: 300}
    runs:
      mangeney2007: {nx: 400, ny: 300}   # the grid of Mangeney et al. (2007) on (2.2, 0.2) m

ch04:
  simulations:
    defaults: {nr: 2000}   # the thesis's 2000 points over L_r = 508.4 mm (dr = 0.254 mm)
  # the 2-D developed cone: dr = 1 mm, 768 azimuthal cells (r dtheta <= 3.6 mm), 96 modes, more fluxes
  simulations_cone2d:
    defaults: {nr: 508, ntheta: 768, perturbation_modes: 96}
    runs:
      q10: {Q_cm3s: 10}
      q12: {Q_cm3s: 11.93}
      q18: {Q_cm3s: 18}
      q25: {Q_cm3s: 25}
      q33: {Q_cm3s: 33}
      q35: {Q_cm3s: 35.16}

ch05:
  simulations:
    # the thesis grid: 50 000 cells on 5 m (dx = 0.1 mm); space-time frames every 10th cell, probes
    # every 1 ms (about 27 steps)
    defaults: {nx: 50000, spacetime_stride: 10, probe_every: 0.001}
    # (the runs themselves, the four of the thesis and their `_local` twins of issue 14, are those of
    # config/config.yaml at this grid)
