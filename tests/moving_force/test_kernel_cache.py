"""The test session's warm-up compiles the free vibration's chunks for the types the passage
calls them with (tests/helpers/warm_kernels.py)."""

from __future__ import annotations

import pytest
from helpers.warm_kernels import FREE_CHUNKS

from solver._numba_cache import cached_signatures
from solver.moving_force import _kernel


def test_the_warm_up_compiles_the_chunks_the_passage_calls() -> None:
    """Every signature of the chunks in numba's cache is the warm-up's :data:`FREE_CHUNKS`:
    a passage that called them with other types would have compiled and cached its own (and
    the warm-up's would save no time). Reads the index written by this session's warm-up or
    by any check run since the kernel last changed."""
    signatures = cached_signatures(_kernel._free_chunks)
    if signatures is None:
        pytest.skip("numba's cache index cannot be read here")
    if not signatures:
        pytest.skip("no chunks in numba's cache yet (a run without the warm-up of xdist)")
    assert all(tuple(sig) == FREE_CHUNKS for sig in signatures), signatures
