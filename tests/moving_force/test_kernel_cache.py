"""The test session's warm-up compiles the free vibration's chunks for the types the passage
calls them with (tests/helpers/warm_kernels.py)."""

from __future__ import annotations

from typing import Any

import pytest
from helpers.warm_kernels import FREE_CHUNKS

from solver.moving_force import _kernel


def _cached_signatures() -> list[Any] | None:
    """The argument types of ``_free_chunks`` in numba's cache index, for this processor
    (None where numba's internals cannot be read)."""
    try:
        index = _kernel._free_chunks._cache._cache_file._load_index()  # type: ignore[attr-defined]
        here = _kernel._free_chunks.targetctx.codegen().magic_tuple()  # type: ignore[attr-defined]
    except Exception:
        return None
    return [key[0] for key in index if key[1] == here]


def test_the_warm_up_compiles_the_chunks_the_passage_calls() -> None:
    """Every signature of the chunks in numba's cache is the warm-up's :data:`FREE_CHUNKS`:
    a passage that called them with other types would have compiled and cached its own (and
    the warm-up's would save no time). Reads the index written by this session's warm-up or
    by any check run since the kernel last changed."""
    signatures = _cached_signatures()
    if signatures is None:
        pytest.skip("numba's cache index cannot be read here")
    if not signatures:
        pytest.skip("no chunks in numba's cache yet (a run without the warm-up of xdist)")
    assert all(tuple(sig) == FREE_CHUNKS for sig in signatures), signatures
