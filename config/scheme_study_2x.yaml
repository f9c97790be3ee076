# Overlay of config/config.yaml: the face-rule scheme study also on twice the default grid
# (500 x 150): qm16 under the four schemes and qm85 with both rules and with both off (the wall
# time of each run is in the summary reproduced/scheme_study/ch03_scheme_study.csv):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      2x: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, kt]}
