#import "/paper/lib.typ": *

= Solver performance <sec-performance>
Measured with `thesislib bench` (JSON) on a 2-core x86_64 virtual machine without a GPU, numba
caches built by `thesislib warm` first; the 2-D keys on the thesis grid 1000 × 300 with a
developed 85 g/s channel. @tab-perf gives the code before the architecture refactor (one driver
for every model) and after it, measured one after the other on the same idle machine; the
numbers are those of the repository's README (`paper/performance.csv` carries them with their
date and commits). The whole default workflow (`snakemake --cores all` from a fresh clone, 96
jobs including 40 simulations) took 21 minutes on that machine, and the test suite 3 min 30 s.
At the thesis's resolution the four chapter-5 runs (50 000 cells) take about four hours in all.

#figure(gentable(gencsv("/paper/performance.csv"), size: 7.5pt, widths: (3fr, 1fr, 1fr)),
  caption: [`thesislib bench` keys before and after the refactor (2-core VM, 2026-12-15;
  `paper/performance.csv`).]) <tab-perf>
