"""PDE systems built on :mod:`thesislib.numerics`: ``avalanche2d`` (ch. 3).

Their kernels live in :mod:`thesislib.numerics`, whose ``warm()`` compiles them.
"""
