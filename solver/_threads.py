"""One BLAS thread while the solver's linear algebra runs; one thread for everything in a
study's worker.

The solver's matrices are small (a few hundred to a few thousand DOFs): multi-threaded BLAS
gains little on them and oversubscribes the cores of a study's worker processes. It also
changes the order of floating-point sums, so an eigen-analysis run with 1 or 2 BLAS threads
gives modes that differ in the last digits, and a passage's indices by up to 1e-8. Running
those steps on one thread makes every result independent of the environment's thread
variables (``OPENBLAS_NUM_THREADS`` and the like) and of the executor
(tests/test_parametric.py compares serial, local processes and Dask to 1e-12).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import ParamSpec, TypeVar

import numba
from threadpoolctl import ThreadpoolController

__all__ = ["one_thread", "single_threaded_blas"]

P = ParamSpec("P")
R = TypeVar("R")


@functools.cache
def _controller() -> ThreadpoolController:
    """The thread pools of the loaded BLAS/OpenMP libraries (inspected once)."""
    return ThreadpoolController()


@contextmanager
def one_thread() -> Iterator[None]:
    """BLAS, LAPACK, OpenMP and numba on one thread for the duration (a study's case: the
    executor runs cases side by side)."""
    before = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        with _controller().limit(limits=1):
            yield
    finally:
        numba.set_num_threads(before)


def single_threaded_blas(func: Callable[P, R]) -> Callable[P, R]:
    """Decorator: run ``func`` with one BLAS/LAPACK thread (numba's parallel kernels keep
    their threads: their lanes are independent, so their results do not depend on them)."""

    @functools.wraps(func)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        with _controller().limit(limits=1, user_api="blas"):
            return func(*args, **kwargs)

    return wrapper
