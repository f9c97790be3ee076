"""thesislib: executable reproduction of F. M. Rocha's PhD thesis on dense granular flows.

Modules
-------
materials   frozen parameter sets (thesis tables) and the chapter-5 mixture rules
friction    the one implementation of the friction laws, thresholds and nu
profiles    through-depth velocity profiles and segregation flux functions
data        experimental values quoted in the thesis, with provenance
channel     chapter 3 steady leveed-channel theory
results     result files of the simulations: paths, loading, the missing-result policy
analysis    measurements on results and comparison rows, one module per chapter
figures     one module per chapter, one function per figure (plots what analysis returns)
tables      parameter, derived and comparison tables (CSV and LaTeX)
bench       ``thesislib bench``: one benchmark module per subject
cli         the ``thesislib`` command used by the Snakemake workflow
"""

__version__ = "0.1.0"


def _invalidate_stale_numba_cache() -> None:
    """numba keys a cached kernel on its own source file only, so an edit to a
    kernel it inlines from another module (e.g. friction.py inside the solvers)
    would leave a stale compiled kernel.  Whenever any source file of the
    package changes, drop every cached kernel of the package (they are rebuilt
    on first use; ``thesislib warm`` does it once before parallel jobs)."""
    import hashlib
    import os
    from pathlib import Path

    if os.environ.get("NUMBA_CACHE_DIR"):
        return  # a relocated cache is managed by the user
    here = Path(__file__).resolve().parent
    try:
        srcs = sorted(here.rglob("*.py"))
        digest = hashlib.sha256(b"".join(p.read_bytes() for p in srcs)).hexdigest()
        stamp = here / "__pycache__" / "numba-sources.sha256"
        if stamp.exists() and stamp.read_text() == digest:
            return
        for cache in here.rglob("__pycache__"):
            for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
                f.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:
        pass


_invalidate_stale_numba_cache()
