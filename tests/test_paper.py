"""The manuscript paper/main.typ compiles (thesislib.paper), against the outputs it reads.

The test builds a repository root in a temporary folder holding a copy of paper/, the tables
the paper reads that need no simulation, generated for real under config/test.yaml by the
``thesislib table`` command (so the numbers that the text takes from them must be found), and
small stand-ins for the figures and for the tables made from simulation results (a blank PNG; a
CSV with a provenance comment line).  Every figure and table the paper reads must be a
registered Snakemake target; the paper must compile to a PDF, the same bytes twice; a missing
input must be refused with one line naming it and its Snakemake target, leaving no PDF.
"""

import shutil
import struct
import zlib
from pathlib import Path

import pytest

from thesislib import paper, tables
from thesislib.cli import load_config, main

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "test.yaml")]

# inputs registered by another branch of this round (issue 12 item 2, the master reproduction
# table, chapter "summary"): accepted unregistered only until that registration is merged
PENDING: set = set()  # inputs not yet made by a registered figure or table (none)


def _png(path: Path, w: int = 8, h: int = 6) -> None:
    """A valid blank grey RGB PNG (a stand-in figure)."""
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + b"\xc0" * (3 * w) for _ in range(h))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                     + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def _needs_results(rel: str) -> bool:
    target = paper.target_of(rel)
    if not target:
        return True  # a pending registration: stand-in
    inputs = getattr(tables.get(*target.split("/")).func, "inputs", None)
    # a table whose config names no result to read (e.g. the scheme study, read from its committed
    # summary, which may be an input) is made for real
    return bool(inputs and [p for p in inputs(load_config(CONFIGS)) if not p.startswith("reproduced/")])


@pytest.fixture(scope="module")
def paper_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("paper_root")
    shutil.copytree(ROOT / "paper", root / "paper")
    for rel in paper.inputs(ROOT):
        dest = root / rel
        dest.parent.mkdir(parents=True, exist_ok=True)
        if rel.startswith("figures/"):
            _png(dest)
        elif _needs_results(rel):
            # the columns that the paper's row filters read (chapter, run), so that filtered tables have a row
            dest.write_text("# stand-in made by tests/test_paper.py\nchapter,run,quantity,value,note\n"
                            "ch03,qm16,x,1.5,stand-in\nch05,random_phi08,y,2.5e-3,stand-in\n")
        else:
            chapter, name = paper.target_of(rel).split("/")
            assert main(["table", chapter, name, "--config", *CONFIGS,
                         "--out", str(dest), str(dest.with_suffix(".tex"))]) == 0
    return root


def test_every_input_of_the_paper_is_a_registered_target():
    needed = paper.inputs(ROOT)
    assert any(p.startswith("figures/") for p in needed) and any(p.startswith("tables/") for p in needed)
    unregistered = {p for p in needed if not paper.target_of(p)}
    assert unregistered <= PENDING, f"no registered figure or table makes {sorted(unregistered - PENDING)}"
    # the three sections written by other helpers are included by the main file
    main_text = (ROOT / "paper" / "main.typ").read_text() + (ROOT / "paper" / "sections" / "deviations.typ").read_text()
    for section in ("beyond_cone2d", "beyond_coupled", "face_rules"):
        assert f'#include "/paper/sections/{section}.typ"' in main_text


def test_inputs_are_found_in_the_sources(tmp_path):
    (tmp_path / "paper" / "sections").mkdir(parents=True)
    (tmp_path / "paper" / "main.typ").write_text(
        '#image("/figures/ch03/a.png", width: 50%)\n// #image("/figures/ch03/commented.png")\n'
        '#include "/paper/sections/s.typ"\n')
    (tmp_path / "paper" / "sections" / "s.typ").write_text('#let t = gencsv("/tables/ch05/b.csv")\n')
    assert paper.inputs(tmp_path) == ["figures/ch03/a.png", "tables/ch05/b.csv"]
    assert paper.target_of("figures/ch03/fig3_14_qm85_velocity.png") == "ch03/fig3_14_qm85_velocity"
    assert paper.target_of("tables/ch03/no_such_table.csv") == ""


def test_the_paper_compiles_and_is_deterministic(paper_root, tmp_path):
    out = tmp_path / "build" / "paper" / "reproduction.pdf"
    assert main(["paper", "--root", str(paper_root), "--out", str(out)]) == 0
    pdf = out.read_bytes()
    assert pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF")
    assert paper.compile_pdf(paper_root) == pdf  # same sources, same bytes
    assert not [p for p in out.parent.iterdir() if p.name != out.name]  # no temporary left


def test_a_missing_figure_is_refused_with_its_target(paper_root, tmp_path, capsys):
    rel = next(p for p in paper.inputs(paper_root) if p.startswith("figures/"))
    moved = tmp_path / "moved.png"
    shutil.move(paper_root / rel, moved)
    out = tmp_path / "reproduction.pdf"
    try:
        assert main(["paper", "--root", str(paper_root), "--out", str(out)]) == 2
    finally:
        shutil.move(moved, paper_root / rel)
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0
    assert f"the paper needs {rel}, which is missing: make it with `snakemake {rel} --cores all`" in err
    assert not out.exists()


def test_a_source_that_does_not_compile_is_one_line(paper_root, tmp_path, capsys):
    bad = tmp_path / "bad"
    shutil.copytree(paper_root, bad)
    (bad / "paper" / "main.typ").write_text((bad / "paper" / "main.typ").read_text() + "\n#no_such_function()\n")
    out = tmp_path / "reproduction.pdf"
    assert main(["paper", "--root", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("thesislib: error: paper/main.typ does not compile: unknown variable: no_such_function")
    assert "paper/main.typ:" in err and err.count("\n") == 0
    assert not out.exists()


def test_gentable_widths_follow_the_columns(tmp_path):
    """A widths array of another length than the shown columns is an error (Typst would otherwise
    flow the cells into the wrong columns); a dictionary of widths by column name fits any columns."""
    import typst

    (tmp_path / "paper").mkdir()
    shutil.copy(ROOT / "paper" / "lib.typ", tmp_path / "paper" / "lib.typ")
    (tmp_path / "t.csv").write_text("# provenance\na,b,c\n1,2,3\n")
    doc = tmp_path / "paper" / "t.typ"
    head = '#import "/paper/lib.typ": *\n'
    doc.write_text(head + '#gentable(gencsv("/t.csv"), widths: ("a": 2fr, "z": 1fr))\n')
    assert typst.compile(str(doc), root=str(tmp_path))[:4] == b"%PDF"
    doc.write_text(head + '#gentable(gencsv("/t.csv"), widths: (1fr, 2fr))\n')
    with pytest.raises(Exception, match="gentable: 2 widths for 3 columns"):
        typst.compile(str(doc), root=str(tmp_path))
