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
