# Default configuration: every figure and table at a resolution that finishes
# on a laptop (2 cores).  `snakemake --configfile config/paper.yaml` overrides
# these values with the thesis's own resolution; config/test.yaml is the small
# configuration used by CI and by the notebooks under pytest.
resolution: default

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

# Chapter 3 time-dependent simulations (figs 3.14-3.19, section 4.5): one
# Snakemake job each, results/ch03/avalanche2d/<run>.npz.  Any field of
# thesislib.models.avalanche2d.Avalanche2DParams may be set; `dt_max: 1.0e-4`
# restores the thesis's time-step cap.  Default grid: 250 x 75 (dx = 1 cm,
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
