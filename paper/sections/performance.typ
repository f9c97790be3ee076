#import "/paper/lib.typ": *

= Solver performance <sec-performance>
@tab-perf gives the cost of the solvers as measured by `thesislib bench` (JSON) on a 2-core
x86_64 virtual machine without a GPU, with the numba caches built by `thesislib warm` first, for
the code before the architecture refactor (before one driver advanced every model) and after
it, measured one after the other on the same idle machine; the 2-D keys are on the thesis grid
1000 × 300 with a developed 85 g/s channel. The last rows are wall-clock times of the workflow,
of the test suite and of the runs at the thesis's resolution made so far, on the
same kind of machine, each with its date. The numbers are those of the repository's README;
`paper/performance.csv` carries them with their date and commits. The 2-D step is set by the
CFL condition alone, several times the thesis's cap of $10^(-4)$ s (row `avalanche2d_dt_over_1e-4`),
because the exact static friction keeps the levees static at any step (@sec-ch02). The 1-D
models are serial; Snakemake runs two of their jobs at a time.

#figure(gentable(gencsv("/paper/performance.csv"), size: 7.5pt, widths: (3.4fr, 0.9fr, 0.9fr)),
  caption: [Measured cost of the solvers (`thesislib bench` keys, before and after the refactor,
  2-core VM, 2026-12-15) and wall-clock times of the workflow (`paper/performance.csv`).]) <tab-perf>

The thesis-resolution configuration `config/paper.yaml` has not been run in one go. Its runs were
made one by one over several sittings, mostly two at a time on the 2 cores, some beside other
work. @tab-paper-runs sums, by chapter, the wall time of each run as recorded in the headers of
the committed summaries `reproduced/paper/` (table `summary/paper_runs` lists every run with its
grid, wall time and the commit that made it). It counts the runs one after the other, so it is
not the time of the whole configuration on 2 cores; the per-run times depend on what ran beside
them (docs/performance.md, section 4).

#figure(gentable(gencsv("/tables/summary/paper_runs.csv"), keep: ("chapter", "run", "wall time [s]", "status"),
  where: r => r.at("chapter").starts-with("chapter") or r.at("chapter") == "all", size: 7.5pt,
  widths: (0.8fr, 1.3fr, 0.8fr, 2.4fr)),
  caption: [Measured wall time of the runs of `config/paper.yaml`, summed by chapter
  (`tables/summary/paper_runs.csv`, from the headers of `reproduced/paper/`).]) <tab-paper-runs>
