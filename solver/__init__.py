"""ttbi numerical core (SI units throughout), in wings that import only the wings below them:

- :mod:`solver.model` — the bridge, its sections and the trains;
- :mod:`solver.eurocode` — the clauses and data of EN 1990 A2 and EN 1991-2, and the checks;
- :mod:`solver.moving_force` — the bridge's modes, the moving-force sweep and the design check;
- :mod:`solver.interaction` — train–track–bridge interaction: track, vehicles, contact,
  irregularities, passages, indices and the study of one bridge;
- :mod:`solver.design` — the design service and the rules a design applies;
- :mod:`solver.studies` — sizing and parametric studies over many bridges.

Shared leaves below every wing: :mod:`solver.units`, :mod:`solver.provenance`,
:mod:`solver.newmark`, :mod:`solver.executors`. The names below are the API the README shows;
they are imported on first use (``__init__.pyi`` lists them), so ``import solver`` stays
cheap.
"""

import lazy_loader

# the names and their modules are listed once, in __init__.pyi (read by type checkers too)
__getattr__, __dir__, __all__ = lazy_loader.attach_stub(__name__, __file__)
