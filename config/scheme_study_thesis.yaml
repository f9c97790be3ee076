# Overlay of config/config.yaml: the face-rule scheme study on the thesis grid 1000 x 300 (on 2 threads
# of a 2-core machine: 28-48 min per qm16 run alone, 33 min for qm85 with the standard KT speeds alone and
# 56 min with both rules, partly beside other jobs; all made, in reproduced/scheme_study/ch03_scheme_study.csv):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml config/scheme_study_thesis.yaml \
#       -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      thesis: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, kt]}
