#import "/paper/lib.typ": *

#set page(flipped: true, margin: (x: 1.6cm, y: 1.8cm))

= The master reproduction table <sec-master>
Every number the thesis states (its theoretical results, its simulations and the measurements
it quotes), with its place in the thesis (section, equation or figure, page), beside the
reproduced value on the default grid and on the thesis grid, the relative difference and the
explanation of every difference beyond rounding (`tables/summary/reproduction.csv`, made from
`data/thesis_numbers.csv` by the same computations as the chapter tables). Thesis values that
read `[withheld]` in the copy used here are left empty; the thesis-grid column fills in once the
thesis-resolution runs exist (`reproduced/paper/`).

#let data = gencsv("/tables/summary/reproduction.csv")
#let all = rows(data)
#let head = all.at(0)
// the columns shown, where the table has them (the source column is left to the CSV)
#let cols = ("id", "where", "page", "quantity", "unit", "thesis", "±", "reproduced (default grid)",
  "reproduced (thesis grid)", "rel. diff (default grid)", "status", "explanation")
#let widths-of(n) = if n == cols.len() {
  (1.3fr, 0.6fr, 0.4fr, 2fr, 0.5fr, 0.6fr, 0.35fr, 0.75fr, 0.75fr, 0.7fr, 2.4fr, 2.8fr)
} else { none }
#let shown = cols.filter(c => head.contains(c))
#let n = if shown.len() == 0 { head.len() } else { shown.len() }

#show figure: set block(breakable: true)
#if head.contains("chapter") {
  let i = head.position(h => h == "chapter")
  for ch in all.slice(1).map(r => r.at(i)).dedup() [
    #figure(gentable(data, keep: cols, lenient: true, where: r => r.at("chapter") == ch, size: 5.5pt,
        digits: none, widths: widths-of(n)),
      caption: [The master reproduction table, #ch (`tables/summary/reproduction.csv`).])
  ]
} else [
  #figure(gentable(data, keep: cols, lenient: true, size: 5.5pt, digits: none, widths: widths-of(n)),
    caption: [The master reproduction table (`tables/summary/reproduction.csv`).]) <tab-master>
]
