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

ch03:
  simulations:
    # the inflow circle (R = 2.5 cm) needs max(dx, dy) <= R/2, i.e. nx >= 200 and ny >= 24 on 2.5 m x 0.3 m
    # (run mangeney2007 keeps its own grid of config/config.yaml, 220 x 100)
    defaults: {material: sand, zeta_deg: 32.0, Lx: 2.5, Ly: 0.3, nx: 200, ny: 30}
