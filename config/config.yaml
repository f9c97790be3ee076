# Default configuration: every figure and table at a resolution that finishes
# on a laptop (2 cores).  `snakemake --configfile config/paper.yaml` overrides
# these values with the thesis's own resolution; config/test.yaml is the small
# configuration used by CI and by the notebooks under pytest.
resolution: default

figures:
  ch02:
    n_points: 400        # points per curve in the chapter-2 illustrations
