"""PDE systems built on :mod:`thesislib.numerics`, each one physics file plus one registration
(:func:`thesislib.models.registry.register_model`): ``avalanche2d`` (ch. 3), ``cone`` (ch. 4),
``rollwaves1d`` (ch. 5), ``dambreak`` (ch. 2 verification: Ritter's dam break, the worked example
of ``docs/architecture.md``).  Their parameters derive from :class:`thesislib.models.base.ModelParams`
and they run through :class:`thesislib.models.runner.Runner`.

Importing this package registers every model.
"""

from . import avalanche2d, cone, rollwaves1d  # noqa: F401  (each registers itself)
from . import dambreak  # noqa: F401  (ch. 2 verification, the worked example of docs/architecture.md)
from . import cone2d  # noqa: F401  (ch. 4 beyond the thesis: the 2-D developed cone)
from .registry import get, models, register_model, warm_all  # noqa: F401
