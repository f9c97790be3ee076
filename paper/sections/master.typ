#import "/paper/lib.typ": *

= The master reproduction table <sec-master>
Every number the thesis states (its theoretical results, its simulations and the measurements
it quotes), with its place in the thesis, beside the reproduced value on the default grid and on
the thesis grid, the relative difference and the explanation of every difference beyond
rounding (`tables/summary/reproduction.csv`, made from `data/thesis_numbers.csv` by the same
computations as the chapter tables). Thesis values that read `[withheld]` in the copy used here
are left empty.

#show figure: set block(breakable: true)
#figure(gentable(gencsv("/tables/summary/reproduction.csv"), size: 5.5pt, digits: 4),
  caption: [The master reproduction table (`tables/summary/reproduction.csv`).]) <tab-master>
