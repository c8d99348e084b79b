"""Train–track–bridge interaction: the track model (:mod:`track`), the multibody vehicles
(:mod:`vehicle`), wheel–rail contact (:mod:`contact`), track irregularities
(:mod:`irregularity`), the reduced structure (:mod:`reduction`), one passage on it
(:mod:`passage`) and its full-FE reference (:mod:`reference`), running-safety and comfort
indices (:mod:`indices`) and the study of one bridge over speeds and profiles (:mod:`study`).

The names below are imported on first use (``__init__.pyi`` lists them), so that importing
one module of the package (the settings of a study, a track, an irregularity) does not load
the passage's compiled kernel and the vehicles.
"""

import lazy_loader

# the names and their modules are listed once, in __init__.pyi (read by type checkers too)
__getattr__, __dir__, __all__ = lazy_loader.attach_stub(__name__, __file__)
