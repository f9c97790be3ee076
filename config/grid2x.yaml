# Twice the default resolution in every direction (use with `snakemake --configfile config/grid2x.yaml`):
# the middle grid of the convergence tables (tables/<chapter>/convergence.csv), between the default
# grid (config/config.yaml) and the thesis grid (config/paper.yaml).  Its comparison rows are committed
# under reproduced/grid2x/ (thesislib.reproduced).
resolution: grid2x

ch02:
  simulations:
    defaults: {nx: 800}

ch03:
  simulations:
    defaults: {nx: 500, ny: 150}   # dx = 5 mm, dy = 2 mm
    runs:
      mangeney2007: {nx: 440, ny: 200}

ch04:
  simulations:
    defaults: {nr: 4000}   # the default is already the thesis grid (nr = 2000); this is twice it

ch05:
  simulations:
    defaults: {nx: 10000}   # dx = 0.5 mm
