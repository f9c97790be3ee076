# Overlay of config/config.yaml: the face-rule scheme study on the thesis grid 1000 x 300 (28-48 min
# per qm16 run and 33 min per qm85 run alone on 2 threads of a 2-core machine; made so far: all but
# ss_qm85_rules_thesis, in reproduced/scheme_study/ch03_scheme_study.csv):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml config/scheme_study_thesis.yaml \
#       -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      thesis: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, kt]}
