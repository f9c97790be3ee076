# Overlay of config/config.yaml: the face-rule scheme study of qm16 also on twice the default grid
# (500 x 150, 30-60 min per run on 2 cores):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      2x: {qm16: [rules, slowoff, heldoff, kt]}
