"""What numba's cache holds of a compiled function's code for this processor."""

from __future__ import annotations

from typing import Any


def cached_signatures(dispatcher: Any) -> list[Any] | None:
    """The argument types for which numba's cache holds code of the jitted ``dispatcher``
    (``cache=True``) for its present source, compiled for this processor; ``None`` when
    numba's cache cannot be read (the answer is then unknown). Reads numba's cache index, not
    a public interface: any error there answers ``None``. Code compiled for another
    processor (a cache copied from another machine) does not count."""
    try:
        index = dispatcher._cache._cache_file._load_index()
        here = dispatcher.targetctx.codegen().magic_tuple()
        # numba's index keys: (signature, the processor's magic tuple, the code's hashes)
        return [key[0] for key in index if key[1] == here]
    except Exception:  # numba's internals may change: then we do not know
        return None


def compiled_for_this_processor(dispatcher: Any) -> bool | None:
    """Whether numba's cache holds code of ``dispatcher`` for this processor
    (:func:`cached_signatures`): ``False`` when its next call compiles it first, ``None``
    when unknown; code for any argument types counts (the kernels are called with one
    set)."""
    signatures = cached_signatures(dispatcher)
    return None if signatures is None else bool(signatures)
