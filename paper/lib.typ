// Helpers of the manuscript: generated tables (CSV) typeset as they are, generated figures.
// Every path is absolute from the repository root (the paper is compiled with the root as the
// Typst root, thesislib.paper); thesislib.paper.inputs() finds the paths in the calls
// string literals "/figures/..." and "/tables/..." of every source, so that the Snakemake rule
// depends on them: write those calls with a literal path.

// A generated CSV without its provenance comment lines (lines starting with #): Typst's csv()
// refuses a file whose comment lines have another number of fields than the table, so the
// lines are dropped from the text before parsing.  `path` is absolute from the repository root.
#let gencsv(path) = csv(bytes(read(path).split("\n").filter(l => not l.trim().starts-with("#")).join("\n")))

// the rows of a parsed CSV, without any comment row left (first cell starting with #)
#let rows(data) = data.filter(r => r.len() > 0 and not r.at(0).trim().starts-with("#"))

#let _num = regex("^\s*[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?\s*$")

// a number given as text, to `digits` significant digits (integers of up to 6 digits unchanged);
// anything that is not a plain number (or any text when `digits` is none) is returned as it is
#let sig(s, digits: 4) = {
  if digits == none or type(s) != str or s.match(_num) == none { return s }
  let x = float(s.trim())
  if x == 0 or calc.abs(x) >= 1e6 or calc.abs(x) < 1e-4 {
    if x == 0 { return "0" }
    let e = int(calc.floor(calc.log(calc.abs(x), base: 10)))
    let m = calc.round(x / calc.pow(10.0, e), digits: digits - 1)
    return str(m) + "e" + str(e)
  }
  if calc.fract(x) == 0 and calc.abs(x) < 1e6 { return str(int(x)) }
  let e = int(calc.floor(calc.log(calc.abs(x), base: 10)))
  str(calc.round(x, digits: calc.max(0, digits - 1 - e)))
}

// One generated table, typeset from its CSV as it is: a header row and every data row.
//  data:    gencsv("/tables/<chapter>/<name>.csv") (read by the caller, so that the path is literal)
//  keep:    optional list of column names to show (all if none); a name the CSV lacks is an error,
//           unless `lenient` (then the names present are shown, or every column if none is)
//  where:   optional function (row as a dictionary column -> text) -> bool selecting rows
//  widths:  column widths: a dictionary column name -> width (a column it does not name: 1fr), or an
//           array with one width per shown column (another length is an error); default: equal
//           fractions
#let gentable(data, keep: none, where: none, widths: none, size: 7pt, digits: 4, lenient: false) = {
  let all = rows(data)
  let head = all.at(0)
  let body = all.slice(1)
  if where != none {
    body = body.filter(r => where(head.zip(r).to-dict()))
  }
  if keep != none and lenient {
    keep = keep.filter(k => head.contains(k))
    if keep.len() == 0 { keep = none }
  }
  let idx = if keep == none { range(head.len()) } else {
    keep.map(k => {
      let i = head.position(h => h == k)
      assert(i != none, message: "column '" + k + "' not in the table; it has: " + head.join(", "))
      i
    })
  }
  let n = idx.len()
  // header names such as u_steady(H_min) [m/s] may break after _ ( / and before [
  let breakable(t) = t.replace("_", "_\u{200B}").replace("(", "(\u{200B}").replace("/", "/\u{200B}").replace(" [", "\u{200B} [")
  set text(size: size)
  set par(justify: false)
  table(
    columns: if widths == none { (1.6fr,) + (1fr,) * (n - 1) }
      else if type(widths) == dictionary { idx.map(i => widths.at(head.at(i), default: 1fr)) }
      else {
        assert(widths.len() == n, message: "gentable: " + str(widths.len()) + " widths for " + str(n)
          + " columns (" + idx.map(i => head.at(i)).join(", ") + ")")
        widths
      },
    inset: (x: 3pt, y: 2.5pt),
    stroke: (x, y) => if y == 0 { (bottom: 0.6pt) } else { (bottom: 0.2pt + luma(200)) },
    align: left,
    table.header(..idx.map(i => strong(breakable(head.at(i))))),
    ..body.map(r => idx.map(i => [#sig(r.at(i, default: ""), digits: digits)])).flatten(),
  )
}

// a generated figure (PNG) with its caption
#let genfig(img, caption, width: 100%) = figure(image(img, width: width), caption: caption)

// One cell of a generated table: the row whose column `key` reads `value` (its first cell when
// `key` is none), column `col`, to `digits` significant digits.  A missing row or column is an
// error naming it (the paper then does not compile: the test suite sees it).
#let cell(data, value, col, key: none, digits: 3) = {
  let all = rows(data)
  let head = all.at(0)
  let k = if key == none { 0 } else { head.position(h => h == key) }
  let j = head.position(h => h == col)
  assert(k != none, message: "no column " + repr(key) + "; the table has: " + head.join(", "))
  assert(j != none, message: "no column '" + col + "'; the table has: " + head.join(", "))
  let r = all.slice(1).find(r => r.at(k) == value)
  assert(r != none, message: "no row '" + value + "' in column '" + head.at(k) + "'")
  sig(r.at(j), digits: digits)
}
