"""Where runs execute: local worker processes, or a Dask distributed cluster.

An engine takes ``(index, RunSpec)`` pairs and yields ``(index, row)`` pairs as
runs finish, in any order; the driver (:mod:`uavdsl.evaluate.evaluation`)
stores them and puts them back in task order. Both engines execute the same
:func:`~uavdsl.evaluate.runs.run_task`, so the rows are the same whichever ran
them. A worker that dies costs the run it was executing (a ``worker-died``
row), never the evaluation.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.evaluate.runs import RunSpec, failed_row, run_task

__all__ = ["EngineError", "default_workers", "run_inline", "run_local", "run_dask"]

Task = tuple[int, RunSpec]
Result = tuple[int, dict[str, Any]]


MAX_DEATHS_IN_A_ROW = 5
"""Workers that may die one after the other, with no run finished in between, before the
engine gives up (a worker that cannot even start would otherwise fail every run)."""


class EngineError(Exception):
    """The engine cannot run at all (a scheduler that does not answer, a missing extra)."""


def default_workers() -> int:
    """The number of cores this process may use (the same count as the agents' threads)."""
    from uavdsl.runtime.simulation import available_cores

    return available_cores()


def run_inline(tasks: Sequence[Task]) -> Iterator[Result]:
    """Run ``tasks`` one after the other in this process (notebooks, debugging, tests)."""
    for index, spec in tasks:
        yield index, run_task(spec)


def _worker_main(conn: Any, task_function: Callable[[RunSpec], dict[str, Any]]) -> None:
    """A local worker: run the tasks it receives until it receives ``None``."""
    import signal

    # Ctrl-C is the parent's to handle: it stops the evaluation and keeps the finished rows.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        if task is None:
            return
        index, spec = task
        conn.send((index, task_function(spec)))


@dataclass
class _Slot:
    process: Any
    conn: Any
    task: Task | None = None


def run_local(
    tasks: Sequence[Task],
    workers: int,
    task_function: Callable[[RunSpec], dict[str, Any]] = run_task,
) -> Iterator[Result]:
    """Run ``tasks`` in ``workers`` local processes; yields rows as runs finish.

    Processes are started with ``spawn`` (no state inherited from the parent,
    the same on every platform). A process that exits while running a task is
    replaced, and that task's row says ``worker-died``. ``task_function`` must be
    importable by the workers (a module-level function); tests pass one that crashes.
    """
    import multiprocessing
    from multiprocessing.connection import wait

    ctx = multiprocessing.get_context("spawn")
    pending: deque[Task] = deque(tasks)
    slots: list[_Slot] = []

    def start() -> _Slot:
        parent, child = ctx.Pipe()
        process = ctx.Process(target=_worker_main, args=(child, task_function), daemon=True)
        process.start()
        child.close()
        return _Slot(process, parent)

    deaths = 0
    try:
        for _ in range(max(1, min(workers, len(pending)))):
            slots.append(start())
        while True:
            for slot in slots:
                if slot.task is None and pending:
                    slot.task = pending.popleft()
                    slot.conn.send(slot.task)
            busy = [s for s in slots if s.task is not None]
            if not busy:
                return
            ready = wait([s.conn for s in busy])
            for slot in busy:
                if slot.conn not in ready:
                    continue
                task = slot.task
                assert task is not None
                try:
                    result = slot.conn.recv()
                    deaths = 0
                except (EOFError, OSError):
                    deaths += 1
                    if deaths > MAX_DEATHS_IN_A_ROW:
                        raise EngineError(
                            f"{deaths} worker processes in a row died without finishing a run "
                            f"(the last with exit code {slot.process.exitcode}): the workers "
                            "cannot run; nothing was lost, the finished runs are kept"
                        ) from None
                    slot.process.join(timeout=5)
                    code = slot.process.exitcode
                    result = (
                        task[0],
                        failed_row(task[1], "worker-died", f"the worker exited (code {code})"),
                    )
                    slot.conn.close()
                    replacement = start()
                    slot.process, slot.conn = replacement.process, replacement.conn
                slot.task = None
                yield result
    finally:
        for slot in slots:
            try:
                if slot.task is None:
                    slot.conn.send(None)
            except OSError:
                pass
        for slot in slots:
            slot.process.join(timeout=0.5 if slot.task is None else 0)
            if slot.process.is_alive():
                slot.process.terminate()
                slot.process.join(timeout=5)
            slot.conn.close()


def _client(address: str, connect_timeout: float) -> Any:
    try:
        from distributed import Client
    except ImportError:
        raise EngineError(
            "--scheduler needs the Dask distributed package: pip install 'uavdsl[eval]'"
        ) from None
    try:
        return Client(address, timeout=f"{connect_timeout}s", set_as_default=False)
    except (OSError, TimeoutError, ValueError) as exc:
        raise EngineError(
            f"cannot reach the Dask scheduler at {address} within {connect_timeout:g} s: {exc}"
        ) from None


def run_dask(
    tasks: Sequence[Task], address: str | Any, connect_timeout: float = 10.0
) -> Iterator[Result]:
    """Run ``tasks`` on the Dask cluster whose scheduler is at ``address``; rows as they finish.

    ``address`` may also be a ``distributed.Client`` (tests, notebooks). A task
    whose workers keep dying (Dask's ``KilledWorker``) gives a ``worker-died`` row.
    """
    own = isinstance(address, str)
    client = _client(address, connect_timeout) if own else address
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    try:
        keys = [f"uavdsl-run-{index}-{spec.key}" for index, spec in tasks]
        submitted = client.map(run_task, [spec for _, spec in tasks], key=keys, pure=False)
        by_key = {key: task for key, task in zip(keys, tasks, strict=True)}
        for future in as_completed(submitted):
            index, spec = by_key[future.key]
            try:
                row = future.result()
            except KilledWorker as exc:
                row = failed_row(spec, "worker-died", f"Dask workers died running it: {exc}")
            except Exception as exc:  # the task itself never raises: this is the engine's
                row = failed_row(spec, "error", f"{type(exc).__name__}: {exc}")
            future.release()
            yield index, row
    finally:
        if own:
            client.close()
