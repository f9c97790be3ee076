# Overlay of config/config.yaml: the 2-D cone study (table ch04/cone2d_study; variants defined in
# config/config.yaml under ch04: cone2d_study:).  The 9 runs cs_<base>_<variant> take about an hour on one
# core, the fine grid (508 x 512) a third of it:
#   snakemake reproduced/cone2d_study/ch04_cone2d_study.csv --cores all --configfile config/cone2d_study.yaml
ch04:
  cone2d_study:
    study:
      q37: [coarse, fine, a005, a10, a30, modes8, seed1, long]
      q15: [long]
