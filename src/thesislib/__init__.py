"""thesislib: executable reproduction of F. M. Rocha's PhD thesis on dense granular flows.

Modules
-------
materials   frozen parameter sets (thesis tables) and the chapter-5 mixture rules
friction    the one implementation of the friction laws, thresholds and nu
profiles    through-depth velocity profiles and segregation flux functions
data        experimental values quoted in the thesis, with provenance
figures     one module per chapter, one function per figure
tables      parameter and derived-quantity tables (CSV and LaTeX)
cli         the ``thesislib`` command used by the Snakemake workflow
"""

__version__ = "0.1.0"
