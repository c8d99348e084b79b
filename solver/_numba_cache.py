"""Whether numba's cache holds a compiled function's code for this processor."""

from __future__ import annotations

from typing import Any


def compiled_for_this_processor(dispatcher: Any) -> bool | None:
    """Whether numba's cache holds code of the jitted ``dispatcher`` (``cache=True``) for its
    present source, compiled for this processor: ``False`` when its next call compiles it
    first, ``None`` when numba's cache cannot be read (the answer is then unknown). Reads
    numba's cache index, not a public interface: any error there answers ``None``. Code
    compiled for another processor (a cache copied from another machine) does not count;
    code for any argument types counts (the kernels are called with one set)."""
    try:
        index = dispatcher._cache._cache_file._load_index()
        here = dispatcher.targetctx.codegen().magic_tuple()
        # numba's index keys: (signature, the processor's magic tuple, the code's hashes)
        return any(key[1] == here for key in index)
    except Exception:  # numba's internals may change: then we do not know
        return None
