# Second grid of the chapter-5 coupling comparison (issue 14): the eight roll-wave runs of
# config/config.yaml (a01, a05, random_phi08, random_phi04 and their `_local` twins) on 10 000
# cells (dx = 0.5 mm), named <run>_nx10000.  Not part of the default workflow (about 4x the cost
# of the default-grid runs); make them with
#   snakemake --cores 2 results/ch05/rollwaves1d/a01_nx10000.nc ... --configfile config/ch05_grid2.yaml
# (targets before --configfile, which takes every path after it)
# The comparison table (tables/ch05/coupling_comparison) adds their numbers as a convergence
# column when the result files are present.  Each run equals its config/config.yaml twin except
# for nx and its name (tests/models/test_rollwaves1d_coupling.py checks this).
ch05:
  simulations:
    runs:
      a01_nx10000: &g2_a01
        A: 0.1
        nx: 10000
        t_end: 22.0
        output_times: [20.0, 20.6, 21.2, 21.8]
        tracer_t: 20.0
        tracer_front_x: 2.5
        tracer_x: [-0.06, -0.01]
        spacetime_start: 18.0
        spacetime_every: 0.02
        spacetime_x: [3.5, 5.0]
      a05_nx10000: &g2_a05
        <<: *g2_a01
        A: 0.5
      random_phi08_nx10000: &g2_r08
        phi0: 0.8
        nx: 10000
        perturbation: random
        t_end: 32.0
        output_times: [20.0, 32.0]
        tracer_t: 20.0
        tracer_x: [0.2, 0.4]
        spacetime_start: 20.0
        spacetime_every: 0.05
        spacetime_x: [1.0, 3.5]
        probes: [3.25]
      random_phi04_nx10000: &g2_r04
        <<: *g2_r08
        phi0: 0.4
        t_end: 42.0
        output_times: [20.0, 42.0]
      a01_local_nx10000: {<<: *g2_a01, coupling: local}
      a05_local_nx10000: {<<: *g2_a05, coupling: local}
      random_phi08_local_nx10000: {<<: *g2_r08, coupling: local}
      random_phi04_local_nx10000: {<<: *g2_r04, coupling: local}
