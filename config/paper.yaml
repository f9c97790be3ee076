# The thesis's own resolution (use with `snakemake --configfile config/paper.yaml`).
resolution: paper

figures:
  ch02:
    n_points: 2000
