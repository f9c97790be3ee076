"""The import order of the package: materials/friction/profiles -> channel, rollwaves, numerics -> models
-> results -> analysis -> figures, tables -> bench, cli.  Every import counts, function-level ones included."""

import ast
from pathlib import Path

import thesislib

SRC = Path(thesislib.__file__).resolve().parent


def _imports(path: Path) -> set[str]:
    """Absolute names of the thesislib modules that ``path`` imports (anywhere in the file)."""
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    pkg = parts[:-1] if parts[-1] != "__init__" else parts[:-1]
    if parts[-1] == "__init__":
        pkg = parts[:-1]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            base = pkg[: len(pkg) - node.level + 1] if node.level else []
            mod = ".".join(base + ([node.module] if node.module else []))
            if not mod.startswith("thesislib"):
                continue
            out.add(mod)
            for a in node.names:  # ``from . import x`` imports the submodule x
                out.add(f"{mod}.{a.name}")
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("thesislib")}
    return out


def _top(name: str) -> str:
    """thesislib.figures.ch03 -> figures"""
    parts = name.split(".")
    return parts[1] if len(parts) > 1 else ""


def _package_imports(sub: str) -> dict[str, set[str]]:
    base = SRC / sub
    files = sorted(base.rglob("*.py")) if base.is_dir() else [base.with_suffix(".py")]
    return {str(p.relative_to(SRC)): _imports(p) for p in files}


def _offending(sub: str, forbidden: set[str]) -> list[str]:
    return sorted(f"{f} imports {m}" for f, mods in _package_imports(sub).items() for m in mods if _top(m) in forbidden)


def test_figures_import_no_solver():
    assert _offending("figures", {"models", "numerics", "simulate"}) == []


def test_tables_and_analysis_do_not_import_figures():
    assert _offending("tables", {"figures", "bench", "cli"}) == []
    assert _offending("analysis", {"figures", "tables", "bench", "cli"}) == []


def test_channel_imports_neither_figures_nor_benchmarks():
    assert _offending("channel", {"figures", "tables", "analysis", "bench", "cli", "models", "numerics"}) == []


def test_only_the_cli_imports_the_benchmarks():
    users = set()
    for p in SRC.rglob("*.py"):
        rel = p.relative_to(SRC)
        if rel.parts[0] in ("bench", "cli.py"):
            continue
        if any(_top(m) == "bench" for m in _imports(p)):
            users.add(str(rel))
    assert users == set()


def _assert_acyclic(graph: dict[str, set[str]]) -> None:
    """Depth-first search; an edge back to a node on the current path is a cycle."""
    state: dict[str, int] = {}

    def visit(n, stack):
        state[n] = 1
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                raise AssertionError("import cycle: " + " -> ".join(stack + [n, m]))
            if m not in state:
                visit(m, stack + [n])
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n, [])


def test_no_import_cycle_between_subpackages():
    graph: dict[str, set[str]] = {}
    for p in SRC.rglob("*.py"):
        rel = p.relative_to(SRC)
        me = rel.parts[0].removesuffix(".py")
        if me == "__init__":
            continue
        graph.setdefault(me, set()).update(t for t in map(_top, _imports(p)) if t and t != me)
    _assert_acyclic(graph)


def _module_imports(path: Path, modules: set[str]) -> set[str]:
    """Modules of the package that ``path`` imports; ``from . import x`` counts as importing x alone
    (the package itself is already being imported)."""
    rel = path.relative_to(SRC.parent).with_suffix("")
    pkg = list(rel.parts[:-1])
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            base = pkg[: len(pkg) - node.level + 1] if node.level else []
            mod = ".".join(base + ([node.module] if node.module else []))
            subs = {f"{mod}.{a.name}" for a in node.names} & modules
            if node.module is None and subs:
                out |= subs
            else:
                out |= ({mod} & modules) | subs
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names} & modules
    return out


def test_no_import_cycle_between_modules():
    """Module by module (function-level imports included), the import graph has no cycle."""
    files = {}
    for p in SRC.rglob("*.py"):
        name = ".".join(p.relative_to(SRC.parent).with_suffix("").parts)
        files[name.removesuffix(".__init__")] = p
    graph = {n: _module_imports(p, set(files)) - {n} for n, p in files.items()}
    _assert_acyclic(graph)
    assert len(graph) > 40  # the whole package was read
