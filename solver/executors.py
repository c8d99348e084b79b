"""Where the cases of a study run: in this process, on local processes, or on a Dask cluster.

An executor maps a function over independent items and yields ``(item, result)`` pairs as
they complete, in any order. The function given to an executor must not raise (the study
runner wraps every case so that an error becomes part of its result), and must be a
module-level function so that it can be sent to another process.

- :class:`SerialExecutor`: one case after the other in this process (debugging, profiling).
- :class:`LocalExecutor` (the default): a pool of local processes, all cores by default
  (:func:`usable_cores`: those this process may run on).
- :class:`DaskExecutor`: the workers of a ``dask.distributed`` scheduler, e.g.
  ``tcp://host:8786``; every worker needs ttbi installed. ``distributed`` is an optional
  dependency (``pip install 'ttbi[dask]'``).

Faults: a worker process that dies while it runs an item (a crash in compiled code, the
system's out-of-memory killer, ``os._exit``) does not stop the others. Given ``crashed``,
the executor yields ``crashed(item, "worker process died: …")`` as that item's result and
goes on; a local pool is started afresh, and the items that were in flight with it run
again one at a time, so only the item that kills its worker is reported. Local workers end
with the process that started them, even when it is killed (:func:`_end_with_parent`). An
executor that cannot go on (a Dask scheduler that no longer answers) raises
:class:`ExecutorError`.

Every case is self-contained (its own seed, its own model), so the same study gives the same
numbers on every executor.
"""

from __future__ import annotations

import itertools
import logging
import multiprocessing
import os
import signal
import threading
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, CancelledError, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from multiprocessing.connection import Connection
from typing import Any, Protocol, TypeVar

__all__ = [
    "EXECUTORS",
    "DaskExecutor",
    "Executor",
    "ExecutorError",
    "LocalExecutor",
    "SerialExecutor",
    "make_executor",
    "usable_cores",
]

T = TypeVar("T")
R = TypeVar("R")

EXECUTORS = ("serial", "local", "dask")


class ExecutorError(RuntimeError):
    """The executor cannot go on: a Dask scheduler that no longer answers, workers that cannot
    run a case, or a worker that died where no ``crashed`` result was asked for."""


class Executor(Protocol):
    """Runs ``fn`` over items, yielding ``(item, fn(item))`` as each completes."""

    name: str
    workers: int

    def map_unordered(
        self,
        fn: Callable[[T], R],
        items: Sequence[T],
        crashed: Callable[[T, str], R] | None = None,
    ) -> Iterator[tuple[T, R]]:
        """Yield ``(item, fn(item))`` for every item, in completion order.

        ``crashed(item, message)`` is the result of an item whose worker process died
        (without it, such a death raises :class:`ExecutorError`).
        """
        ...

    def close(self) -> None:
        """Release the workers."""
        ...


class SerialExecutor:
    """Every case in this process, in order."""

    name = "serial"
    workers = 1

    def map_unordered(
        self,
        fn: Callable[[T], R],
        items: Sequence[T],
        crashed: Callable[[T, str], R] | None = None,
    ) -> Iterator[tuple[T, R]]:
        # a case that kills its process kills this one: there is no worker to lose
        for item in items:
            yield item, fn(item)

    def close(self) -> None:
        pass

    def __enter__(self) -> SerialExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def usable_cores() -> int:
    """The number of cores this process may run on: its CPU affinity where the system keeps
    one (Linux: ``taskset``, a container's or a batch job's cpuset), else every core of the
    machine. What "all cores" means for a pool of local processes."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:  # pragma: no cover - macOS, Windows: no affinity call
        return os.cpu_count() or 1


class LocalExecutor:
    """A pool of local processes.

    Parameters
    ----------
    workers : int
        Number of processes; 0 (default) = all cores this process may run on
        (:func:`usable_cores`).

    Notes
    -----
    The processes are started by a fork server (a clean process; fresh interpreters on
    Windows), so the pool works from a process that has already run threaded kernels.
    Items are submitted in order and handed out one at a time, so neighbouring cases (the
    study sorts them by bridge and speed) run close together and each process reuses its
    cached bridge model and time-step operator. At most ``2 × workers`` cases are in flight,
    so an interrupted run loses little work.

    A worker that dies breaks the whole pool: every item in flight fails with it. The pool
    is then started afresh and those items run again one at a time; the one whose worker
    dies alone gets ``crashed(item, "worker process died: …")``. The workers end with this
    process, however it ends (:func:`_end_with_parent`).
    """

    name = "local"

    def __init__(self, workers: int = 0) -> None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
            raise ValueError(f"workers = {workers!r}: expected 0 (all cores) or a positive integer")
        self.workers = workers or usable_cores()
        self._pool: ProcessPoolExecutor | None = None
        self._lifeline: tuple[Connection, Connection] | None = None

    def _get_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            # not fork: a process that has run an OpenMP-threaded (numba parallel) kernel
            # cannot be forked safely. A fork server where there is one (Linux, macOS),
            # fresh interpreters elsewhere (Windows)
            ctx: multiprocessing.context.BaseContext
            if "forkserver" in multiprocessing.get_all_start_methods():
                server = multiprocessing.get_context("forkserver")
                server.set_forkserver_preload(["solver.studies.parametric"])
                ctx = server
            else:  # pragma: no cover - Windows
                ctx = multiprocessing.get_context("spawn")
            if self._lifeline is None:
                # the workers wait on the reading end; only this process holds the writing end
                reader, writer = ctx.Pipe(duplex=False)
                self._lifeline = (reader, writer)
            # every worker computes one case on one core: BLAS and OpenMP single-threaded
            # (two workers each starting two BLAS threads on two cores run about 15 %
            # slower, docs/performance.md); set while the workers start, they inherit it
            with _environment(_ONE_THREAD_ENV):
                pool = ProcessPoolExecutor(
                    max_workers=self.workers,
                    mp_context=ctx,
                    initializer=_end_with_parent,
                    initargs=(self._lifeline[0],),
                )
                for f in [pool.submit(os.getpid) for _ in range(self.workers)]:
                    f.result()
            self._pool = pool
        return self._pool

    def map_unordered(
        self,
        fn: Callable[[T], R],
        items: Sequence[T],
        crashed: Callable[[T, str], R] | None = None,
    ) -> Iterator[tuple[T, R]]:
        todo = deque(items)
        alone: deque[T] = deque()  # in flight when a worker died: run again one at a time
        pending: dict[Future[R], T] = {}
        try:
            while todo or alone or pending:
                pool = self._get_pool()
                queue, window = (alone, 1) if alone else (todo, 2 * self.workers)
                try:
                    while queue and len(pending) < window:
                        pending[pool.submit(fn, queue[0])] = queue[0]
                        queue.popleft()
                except BrokenProcessPool:  # a worker died between two results
                    if not pending:
                        self._discard_pool()
                        continue
                done = wait(pending, return_when=FIRST_COMPLETED).done
                if not any(_broke(f) for f in done):
                    for f in done:
                        yield pending.pop(f), f.result()
                    continue
                # a worker died: every item in flight fails with the pool
                wait(pending)
                hit = [item for f, item in pending.items() if _broke(f)]
                finished = [(item, f.result()) for f, item in pending.items() if not _broke(f)]
                pending.clear()
                death = self._discard_broken_pool()
                yield from finished
                if len(hit) > 1:
                    alone.extend(hit)
                elif crashed is None:
                    raise ExecutorError(f"a local worker process died: {death}")
                else:
                    yield hit[0], crashed(hit[0], f"worker process died: {death}")
        finally:
            for f in pending:
                f.cancel()

    def _discard_broken_pool(self) -> str:
        """Shut the broken pool down and say how the worker that broke it ended ("exit code 7",
        "killed by SIGSEGV …"). The exit codes are read only after the shutdown: until then the
        pool's manager thread is joining the same processes, and two threads reading one fork
        server's status pipe race for its single message (the loser reads the pipe's end and
        multiprocessing reports exit code 255)."""
        # the pool's processes are not public; without them the message says less
        procs = list((getattr(self._pool, "_processes", None) or {}).values())
        self._discard_pool()
        codes = [
            p.exitcode
            for p in procs
            if p.exitcode is not None and p.exitcode not in (0, -signal.SIGTERM)
        ]
        return _describe_exit(codes[0]) if codes else "it ended without a result"

    def _discard_pool(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def close(self) -> None:
        self._discard_pool()
        if self._lifeline is not None:
            for end in self._lifeline:
                end.close()
            self._lifeline = None

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _broke(f: Future[Any]) -> bool:
    return isinstance(f.exception(), BrokenProcessPool)


def _describe_exit(code: int) -> str:
    """A worker's exit code for people: ``"exit code 7"``, ``"killed by SIGKILL (…)"``."""
    if code >= 0:
        return f"exit code {code}"
    try:
        name = signal.Signals(-code).name
    except ValueError:
        return f"killed by signal {-code}"
    hint = {
        "SIGKILL": " (the system's out-of-memory killer, or killed by hand)",
        "SIGSEGV": " (a crash in compiled code)",
        "SIGBUS": " (a crash in compiled code)",
        "SIGABRT": " (a crash in compiled code)",
    }.get(name, "")
    return f"killed by {name}{hint}"


def _end_with_parent(lifeline: Connection) -> None:
    """Initializer of a local worker: end the worker when the process of the pool ends.

    A worker's parent is the fork server, which lives as long as its workers do, so neither
    the parent's pid nor a parent-death signal tells when the study's process is gone. The
    reading end of a pipe does: it reaches its end when the last writing end closes, and
    only the study's process holds one, so it closes however that process ends (SIGKILL
    included). A thread waits for it and ends the worker; with no worker left, the fork
    server and the resource tracker end too. While a compiled kernel holds the interpreter
    lock the thread waits for it (seconds for one passage).
    """

    def watch() -> None:
        try:
            while True:
                lifeline.recv_bytes()
        except (EOFError, OSError):
            pass
        os._exit(1)

    threading.Thread(target=watch, name="ttbi-parent-watch", daemon=True).start()


_END = object()


def _windowed(
    submit: Callable[[Any], Any],
    wait_any: Callable[[list[Any]], Iterable[Any]],
    items: Sequence[T],
    window: int,
    failed: Callable[[T, Exception], Any],
) -> Iterator[tuple[T, Any]]:
    """Keep at most ``window`` items in flight; yield ``(item, result)`` as each completes.

    ``submit(item)`` returns a future, ``wait_any(futures)`` those that are done (at least
    one); the result of a future that raised is ``failed(item, error)`` (which may raise).
    Futures still pending when the caller stops are cancelled.
    """
    pending: dict[Any, T] = {}
    it = iter(items)
    try:
        for item in itertools.islice(it, window):
            pending[submit(item)] = item
        while pending:
            for f in wait_any(list(pending)):
                item = pending.pop(f)
                try:
                    result = f.result()
                except Exception as exc:
                    result = failed(item, exc)
                yield item, result
                nxt: Any = next(it, _END)
                if nxt is not _END:
                    pending[submit(nxt)] = nxt
    finally:
        for f in pending:
            f.cancel()


_ONE_THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}
"""Environment of the worker processes: one thread for BLAS, OpenMP and numba."""


@contextmanager
def _environment(values: dict[str, str]) -> Iterator[None]:
    """Set environment variables for the duration (those the user set are kept)."""
    saved = {k: os.environ.get(k) for k in values}
    for k, v in values.items():
        if saved[k] is None:
            os.environ[k] = v
    try:
        yield
    finally:
        for k, old in saved.items():
            if old is None:
                os.environ.pop(k, None)


class DaskExecutor:
    """The workers of a Dask distributed scheduler.

    Parameters
    ----------
    address : str, optional
        Scheduler address, e.g. ``"tcp://10.0.0.5:8786"``.
    client : distributed.Client, optional
        An existing client (the address is then ignored).
    timeout : float
        How long to wait for the scheduler to answer [s].

    Notes
    -----
    At most ``2 × workers`` cases are in flight (never fewer than 4), so an interrupted
    run loses little work and the scheduler always has a queue to hand out. A case whose
    workers all die (Dask tries it on a few before giving up, ``KilledWorker``) gets
    ``crashed(item, "worker process died: …")``. A scheduler that no longer answers, or
    workers that cannot run a case at all, raise :class:`ExecutorError`.

    Dask sends pickled data both ways, and unpickling runs code: connect only to a scheduler
    you trust, and let only trusted workers join it (docs/reliability.md).
    """

    name = "dask"

    def __init__(
        self, address: str | None = None, client: Any = None, timeout: float = 20.0
    ) -> None:
        try:
            import distributed
        except ImportError as exc:  # pragma: no cover - depends on the installation
            raise RuntimeError(
                "the Dask executor needs the 'distributed' package: pip install 'ttbi[dask]'"
            ) from exc
        self._own = client is None
        if client is None:
            if not address:
                raise ValueError(
                    "scheduler = '': expected a Dask scheduler address such as 'tcp://host:8786'"
                )
            try:
                client = distributed.Client(address, timeout=f"{timeout}s")
            except (OSError, TimeoutError) as exc:
                raise RuntimeError(
                    f"scheduler = {address!r}: no Dask scheduler answered there ({exc})"
                ) from exc
        else:
            address = str(getattr(client.scheduler, "address", "") or "")
        self.address = address
        self._client = client
        self._distributed = distributed
        self._lost = False
        n = len(client.scheduler_info().get("workers", {}))
        self.workers = max(1, n)

    def map_unordered(
        self,
        fn: Callable[[T], R],
        items: Sequence[T],
        crashed: Callable[[T, str], R] | None = None,
    ) -> Iterator[tuple[T, R]]:
        from distributed.scheduler import KilledWorker

        wait_any = self._distributed.wait

        def failed(item: T, exc: Exception) -> R:
            if isinstance(exc, KilledWorker) and crashed is not None:
                return crashed(
                    item, "worker process died: every Dask worker that ran it died (KilledWorker)"
                )
            raise self._stopped(exc) from exc

        try:
            yield from _windowed(
                lambda item: self._client.submit(fn, item, pure=False),
                lambda fs: wait_any(fs, return_when="FIRST_COMPLETED").done,
                items,
                max(4, 2 * self.workers),
                failed,
            )
        except ExecutorError:
            raise
        except Exception as exc:  # waiting or submitting: the connection is gone
            raise self._stopped(exc) from exc

    def _stopped(self, exc: Exception) -> ExecutorError:
        """The error that ends the run: a lost scheduler, or workers that cannot run a case."""
        where = self.address or "(address unknown)"
        lost = isinstance(exc, CancelledError | OSError | TimeoutError)
        if lost or getattr(self._client, "status", "running") != "running":
            self._lost = True
            return ExecutorError(
                f"the Dask scheduler {where} no longer answers ({type(exc).__name__}); "
                "the cases it had in hand are lost"
            )
        return ExecutorError(
            f"the Dask workers of {where} could not run a case ({type(exc).__name__}: {exc}); "
            "every worker needs the same ttbi version as this machine"
        )

    def close(self) -> None:
        if self._own:
            if self._lost:
                # the client logs its failed reconnection with tracebacks: the run has
                # already said what happened
                with _quiet("distributed"):
                    self._client.close(timeout=5)
            else:
                self._client.close()

    def __enter__(self) -> DaskExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@contextmanager
def _quiet(library: str) -> Iterator[None]:
    """Silence a library's loggers (``library`` and every ``library.…``) for the duration."""
    names = [library, *(n for n in logging.root.manager.loggerDict if n.startswith(library + "."))]
    loggers = [logging.getLogger(n) for n in names]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)


def make_executor(
    name: str = "local", workers: int = 0, scheduler: str | None = None
) -> SerialExecutor | LocalExecutor | DaskExecutor:
    """The executor called ``name`` ("serial", "local" or "dask")."""
    if name == "serial":
        return SerialExecutor()
    if name == "local":
        return LocalExecutor(workers)
    if name == "dask":
        return DaskExecutor(scheduler)
    raise ValueError(f"executor = {name!r}: expected one of {', '.join(EXECUTORS)}")
