"""The ranges of command-line option values, checked in one place for every command.

Typer converts an option's text to its type (``--seed`` an int, ``--time-limit``
a float, where ``inf`` and ``nan`` are floats too); the callbacks here then
check the range, and a value outside it stops the command before any work
with one line on stderr, ``uavdsl: error: E909 --seed ...``, and exit code 2.
A command declares an option with the callback::

    seed: Annotated[int, typer.Option("--seed", callback=options.seed)] = 0
"""

from __future__ import annotations

import math
from typing import NoReturn

import typer

from uavdsl import limits
from uavdsl.cli.common import EXIT_CANNOT_RUN

__all__ = ["seed", "time_limit", "step", "budget"]


def _bad(param: typer.CallbackParam, value: object, rule: str) -> NoReturn:
    name = param.opts[0] if param.opts else str(param.name)
    from uavdsl.render.codes import BAD_OPTION  # render imports much: only on an error

    typer.echo(f"uavdsl: error: {BAD_OPTION} {name} {rule}, got {value!r:.40}", err=True)
    raise typer.Exit(EXIT_CANNOT_RUN)


def seed(param: typer.CallbackParam, value: int | None) -> int | None:
    """``--seed``: an integer in ``0..MAX_SEED`` (clingo's seeds are unsigned 32-bit)."""
    if value is not None and not 0 <= value <= limits.MAX_SEED:
        _bad(param, value, f"must be an integer in 0..{limits.MAX_SEED}")
    return value


def time_limit(param: typer.CallbackParam, value: float | None) -> float | None:
    """``--time-limit``: finite seconds, more than 0 and at most ``MAX_TIME_LIMIT``."""
    if value is not None and not (math.isfinite(value) and 0 < value <= limits.MAX_TIME_LIMIT):
        _bad(param, value, f"must be a number of seconds in (0, {limits.MAX_TIME_LIMIT:g}]")
    return value


def step(param: typer.CallbackParam, value: int | None) -> int | None:
    """``--step``: an integer in ``0..MAX_HORIZON``."""
    if value is not None and not 0 <= value <= limits.MAX_HORIZON:
        _bad(param, value, f"must be an integer in 0..{limits.MAX_HORIZON}")
    return value


def budget(param: typer.CallbackParam, value: int | None) -> int | None:
    """The agents' ``--budget``: solver conflicts per reasoning call, in ``1..MAX_BUDGET``."""
    if value is not None and not 1 <= value <= limits.MAX_BUDGET:
        _bad(param, value, f"must be a number of conflicts in 1..{limits.MAX_BUDGET}")
    return value
