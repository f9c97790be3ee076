# Overlay of config/config.yaml: the 2-D cone study (table ch04/cone2d_study; variants defined in
# config/config.yaml under ch04: cone2d_study:).  The runs cs_<base>_<variant> take about two hours on one
# core, the three fine-grid ones (508 x 512) most of it:
#   snakemake reproduced/cone2d_study/ch04_cone2d_study.csv --cores all --configfile config/cone2d_study.yaml
ch04:
  cone2d_study:
    study:
      q37: [coarse, fine, a005, a10, a30, modes8, seed1, long, a30coarse, a30fine, a30seed1, a30long,
            a30m96fine]
      q29: [a30]
      q22: [a30]
      q15: [long, a30]
